/* A wall-state model of the mDBC family written in C against the ABI version 2 header: the
 * zeroth-order variant, where each boundary particle takes the Shepard density sampled at its
 * ghost node, rho0 at a dry ghost, clamped below at rho0 (no negative wall pressure).
 * The file is built as libsphwave_boundary_shepard.so, so its name is `shepard`. */
#include <stdlib.h>

#include "sphwave_plugin.h"
#include "common.h"

/* Below this kernel sum (1 with a full support) no fluid lies within the ghost's support. */
#define DRY_KERNEL_SUM 1e-9

typedef struct Shepard {
    double density;
} Shepard;

static int32_t create(const Setting *settings, size_t n_settings, const Environment *env, void **handle_out,
                      ErrorBuf *err) {
    (void)settings;
    if (n_settings != 0) {
        return fail(err, STATUS_BAD_SETTINGS, "unknown setting (plugin `shepard`; it takes no settings)");
    }
    if (env == NULL || handle_out == NULL) {
        return fail(err, STATUS_FAILED, "null environment or handle pointer");
    }
    if (!SPHWAVE_HAS_FIELD(env, Environment, density) || !(env->density > 0.0)) {
        return fail(err, STATUS_FAILED, "needs a positive reference density");
    }
    Shepard *state = malloc(sizeof *state);
    if (state == NULL) {
        return fail(err, STATUS_FAILED, "out of memory");
    }
    state->density = env->density;
    *handle_out = state;
    return STATUS_OK;
}

static void destroy(void *handle) {
    free(handle);
}

static int32_t layout(const void *handle, BoundaryLayoutC *out, ErrorBuf *err) {
    (void)handle;
    if (out == NULL) {
        return fail(err, STATUS_FAILED, "null layout pointer");
    }
    /* Whole fields only: a host's struct holds the fields its `size` covers. */
    if (!SPHWAVE_HAS_FIELD(out, BoundaryLayoutC, ghost_state)) {
        return fail(err, STATUS_FAILED, "the host's layout has no ghost state: it cannot run this model");
    }
    out->layers = 3;
    out->first_layer_depth = 0.5;
    out->joins_sums = 1;
    out->pair_forces = 0;
    out->force_range = 0.0;
    out->ghost_state = 1;
    return STATUS_OK;
}

static int32_t wall_density(const void *handle, const GhostBatch *ghosts, double *density_out, ErrorBuf *err) {
    const Shepard *state = handle;
    if (state == NULL || ghosts == NULL) {
        return fail(err, STATUS_FAILED, "null handle or ghost batch");
    }
    if (!SPHWAVE_HAS_FIELD(ghosts, GhostBatch, kernel_sum)) {
        return fail(err, STATUS_FAILED, "the host's ghost batch has no kernel sums");
    }
    size_t n = ghosts->n;
    if (n > 0 && (density_out == NULL || ghosts->shepard_density == NULL || ghosts->kernel_sum == NULL)) {
        return fail(err, STATUS_FAILED, "null array in the ghost batch");
    }
    for (size_t i = 0; i < n; i++) {
        double rho = ghosts->kernel_sum[i] < DRY_KERNEL_SUM ? state->density : ghosts->shepard_density[i];
        density_out[i] = rho < state->density ? state->density : rho;
    }
    return STATUS_OK;
}

static const PluginDescriptor DESCRIPTOR = {
    .abi_version = ABI_VERSION,
    .size = sizeof(PluginDescriptor),
    .role = ROLE_BOUNDARY,
    .name = STR_REF("shepard"),
    .description = STR_REF("Zeroth-order wall state: the Shepard density at the ghost node, at least rho0"),
    .create = create,
    .destroy = destroy,
    .layout = layout,
    .wall_density = wall_density,
};

uint32_t sphwave_plugin_abi_version(void) {
    return ABI_VERSION;
}

const PluginDescriptor *sphwave_plugin_descriptor(void) {
    return &DESCRIPTOR;
}
