/* Small helpers the C test plugins share: the error buffer and setting keys. */
#ifndef SPHWAVE_C_PLUGIN_COMMON_H
#define SPHWAVE_C_PLUGIN_COMMON_H

#include <string.h>

/* Writes `message` into the host's error buffer (cut at its capacity) and returns `status`. */
static inline int32_t fail(ErrorBuf *err, int32_t status, const char *message) {
    if (err != NULL) {
        size_t n = strlen(message);
        if (n > ERROR_CAPACITY) {
            n = ERROR_CAPACITY;
        }
        memcpy(err->bytes, message, n);
        err->len = n;
    }
    return status;
}

/* Whether the borrowed string `s` is `word`. */
static inline int is_word(StrRef s, const char *word) {
    size_t n = strlen(word);
    return s.len == n && (n == 0 || memcmp(s.ptr, word, n) == 0);
}

#define STR_REF(literal) { (const uint8_t *)(literal), sizeof(literal) - 1 }

#endif
