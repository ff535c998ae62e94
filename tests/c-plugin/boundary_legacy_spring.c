/* A boundary model built against the frozen ABI version 1 header, as a plugin written before
 * version 2 was: the host must still load it and build version-1 structs for its calls.
 * One line of particles pushing a fluid particle along the normal with
 *   a = stiffness c_s^2 / h * (1 - |r_perp| / h)   for |r_perp| < h and |x| < dp, else 0.
 * Built as libsphwave_boundary_legacy_spring.so: its name is `legacy_spring`. */
#include <stdlib.h>

#include "sphwave_plugin_v1.h"
#include "common.h"

typedef struct Spring {
    double scale;
    double h;
    double dp;
} Spring;

static const StrRef KEYS[] = {STR_REF("stiffness")};

static int32_t create(const Setting *settings, size_t n_settings, const Environment *env, void **handle_out,
                      ErrorBuf *err) {
    if (env == NULL || handle_out == NULL || (n_settings > 0 && settings == NULL)) {
        return fail(err, STATUS_FAILED, "null settings, environment or handle pointer");
    }
    double stiffness = 1.0;
    /* Version 1: a plain array of version-1 settings, no size. */
    for (size_t i = 0; i < n_settings; i++) {
        if (!is_word(settings[i].key, "stiffness") || settings[i].kind != SETTING_NUMBER) {
            return fail(err, STATUS_BAD_SETTINGS, "unknown setting (plugin `legacy_spring`; allowed keys: stiffness)");
        }
        stiffness = settings[i].number;
    }
    if (!(env->sound_speed > 0.0 && env->smoothing_length > 0.0 && env->spacing > 0.0)) {
        return fail(err, STATUS_FAILED, "needs a positive sound speed, smoothing length and spacing");
    }
    Spring *state = malloc(sizeof *state);
    if (state == NULL) {
        return fail(err, STATUS_FAILED, "out of memory");
    }
    state->scale = stiffness * env->sound_speed * env->sound_speed / env->smoothing_length;
    state->h = env->smoothing_length;
    state->dp = env->spacing;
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
    out->layers = 1;
    out->first_layer_depth = 0.5;
    out->joins_sums = 0;
    out->pair_forces = 1;
    out->force_range = 1.0;
    return STATUS_OK;
}

static int32_t wall_acceleration(const void *handle, const PairBatch *batch, double *accel_out, ErrorBuf *err) {
    const Spring *state = handle;
    if (state == NULL || batch == NULL) {
        return fail(err, STATUS_FAILED, "null handle or pair batch");
    }
    for (size_t i = 0; i < batch->n; i++) {
        double q = batch->perpendicular[i] / state->h;
        int near = q < 1.0 && batch->tangential[i] < state->dp;
        accel_out[i] = near ? state->scale * (1.0 - q) : 0.0;
    }
    return STATUS_OK;
}

static const PluginDescriptor DESCRIPTOR = {
    .abi_version = ABI_VERSION,
    .size = sizeof(PluginDescriptor),
    .role = ROLE_BOUNDARY,
    .name = STR_REF("legacy_spring"),
    .description = STR_REF("A linear wall spring, built against ABI version 1"),
    .create = create,
    .destroy = destroy,
    .layout = layout,
    .wall_acceleration = wall_acceleration,
    .setting_keys = KEYS,
    .setting_key_count = 1,
};

uint32_t sphwave_plugin_abi_version(void) {
    return ABI_VERSION;
}

const PluginDescriptor *sphwave_plugin_descriptor(void) {
    return &DESCRIPTOR;
}
