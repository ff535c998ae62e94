/* An equation of state written in C against the ABI version 2 header:
 * P = c_s^2 (rho - rho0) + background, with the setting `background` [Pa] (default 0).
 * Built as libsphwave_eos_offset_linear.so: its name is `offset_linear`. */
#include <stdlib.h>

#include "sphwave_plugin.h"
#include "common.h"

typedef struct OffsetLinear {
    double density;
    double c2;
    double background;
} OffsetLinear;

static const StrRef KEYS[] = {STR_REF("background")};

/* Setting `i` of the host's array: its elements lie `size` bytes apart (the first's size). */
static const Setting *setting_at(const Setting *settings, size_t i) {
    return (const Setting *)((const char *)settings + i * settings[0].size);
}

static int32_t create(const Setting *settings, size_t n_settings, const Environment *env, void **handle_out,
                      ErrorBuf *err) {
    if (env == NULL || handle_out == NULL || (n_settings > 0 && settings == NULL)) {
        return fail(err, STATUS_FAILED, "null settings, environment or handle pointer");
    }
    if (!SPHWAVE_HAS_FIELD(env, Environment, sound_speed) || !(env->density > 0.0 && env->sound_speed > 0.0)) {
        return fail(err, STATUS_FAILED, "needs a positive reference density and sound speed");
    }
    double background = 0.0;
    for (size_t i = 0; i < n_settings; i++) {
        const Setting *s = setting_at(settings, i);
        if (!SPHWAVE_HAS_FIELD(s, Setting, number) || !is_word(s->key, "background") || s->kind != SETTING_NUMBER) {
            return fail(err, STATUS_BAD_SETTINGS,
                        "unknown setting or not a number (plugin `offset_linear`; allowed keys: background)");
        }
        background = s->number;
    }
    OffsetLinear *state = malloc(sizeof *state);
    if (state == NULL) {
        return fail(err, STATUS_FAILED, "out of memory");
    }
    state->density = env->density;
    state->c2 = env->sound_speed * env->sound_speed;
    state->background = background;
    *handle_out = state;
    return STATUS_OK;
}

static void destroy(void *handle) {
    free(handle);
}

static int32_t pressure(const void *handle, const double *density, double *pressure_out, size_t n, ErrorBuf *err) {
    const OffsetLinear *state = handle;
    if (state == NULL || (n > 0 && (density == NULL || pressure_out == NULL))) {
        return fail(err, STATUS_FAILED, "null handle or array");
    }
    for (size_t i = 0; i < n; i++) {
        pressure_out[i] = state->c2 * (density[i] - state->density) + state->background;
    }
    return STATUS_OK;
}

static const PluginDescriptor DESCRIPTOR = {
    .abi_version = ABI_VERSION,
    .size = sizeof(PluginDescriptor),
    .role = ROLE_EOS,
    .name = STR_REF("offset_linear"),
    .description = STR_REF("P = c_s^2 (rho - rho0) + background"),
    .create = create,
    .destroy = destroy,
    .pressure = pressure,
    .setting_keys = KEYS,
    .setting_key_count = 1,
};

uint32_t sphwave_plugin_abi_version(void) {
    return ABI_VERSION;
}

const PluginDescriptor *sphwave_plugin_descriptor(void) {
    return &DESCRIPTOR;
}
