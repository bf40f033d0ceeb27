/**
 * @file rs_keyfile.h
 * @brief The per-ECU service key file, read by ringwear-ecu (the ECU's
 *        copy) and by the service tool (the tester's copy).
 *
 * Format: hex digits, two per byte, whitespace anywhere ignored; the key is
 * RW_SVC_KEY_MIN..RW_SVC_KEY_MAX bytes (firmware/store/rw_svc.h).
 */
#ifndef RS_KEYFILE_H
#define RS_KEYFILE_H

#include <stddef.h>
#include <stdint.h>

#include "rs_config.h"

/**
 * Read the key at path into key[0..cap) and set *len.  RS_OK; RS_E_IO when
 * the file cannot be opened or read; RS_E_VALUE for anything but an even
 * number of hex digits giving RW_SVC_KEY_MIN..min(cap, RW_SVC_KEY_MAX)
 * bytes.  The message (one line, naming the file) is in err.  On failure
 * the part of key already read is cleared.
 */
rs_status_t rs_keyfile_read(const char *path, uint8_t *key, size_t cap, size_t *len, rs_err_t *err);

#endif /* RS_KEYFILE_H */
