/**
 * @file rs_calimg.h
 * @brief Calibration images on the host: write one from a built calibration
 *        (`ringsim calgen --out`), read and check one (`ringwear-ecu --cal`,
 *        `ringsim compare --cal`, `ringsim calgen --info`).  The format and its
 *        check are the firmware's (firmware/est/rw_cal_img.h); docs/CALIBRATION.md.
 *
 * Ownership: rs_calimg_t owns its bytes (heap); rs_calimg_free releases them and
 * every pointer into them.
 */
#ifndef RS_CALIMG_H
#define RS_CALIMG_H

#include "rs_calgen.h"
#include "rw_cal_img.h"

/** A loaded, checked image: cal and hdr point into bytes. */
typedef struct {
    void *bytes;                 /**< the file's contents (4-byte aligned) */
    uint32_t len;                /**< its length [bytes] */
    const rw_cal_t *cal;         /**< the calibration (faces self-relative inside bytes) */
    const rw_cal_img_hdr_t *hdr; /**< its header */
} rs_calimg_t;

/**
 * Write cal (rings pointing into its face[]), built from cfg, the engine file at engine_path, as an
 * image at path, atomically: identical faces merged (byte comparison), the header with the engine
 * id (rs_config_id of cfg), its cylinder count and the engine file's name without directories
 * (truncated to RW_CAL_IMG_NAME_LEN - 1), flags RW_CAL_IMG_F_*.  RS_OK, RS_E_IO or RS_E_VALUE with
 * one line in err.  *bytes_out (if not NULL) receives the image size.
 */
rs_status_t rs_calimg_write(const char *path, const rs_cal_t *cal, const rs_config_t *cfg, const char *engine_path,
                            unsigned flags, uint32_t *bytes_out, rs_err_t *err);

/** Read and check the image at path (rw_cal_img_check).  RS_OK, RS_E_IO (cannot open or read) or
 * RS_E_VALUE (refused: the reason in err, e.g. "CRC-32 mismatch (corrupt)"). */
rs_status_t rs_calimg_read(const char *path, rs_calimg_t *img, rs_err_t *err);

/** Copy img's calibration into out, one face per ring (out's rings pointing into out->face[]). */
void rs_calimg_to_cal(const rs_calimg_t *img, rs_cal_t *out);

/**
 * What `compare` does with `--cal CAL`: read and check the image, refuse it if it was made for
 * another engine file (rs_config_id of cfg, the file at engine_path) or for the other face model
 * (rigid: RW_CAL_IMG_F_RIGID), and copy it into out.  RS_OK, RS_E_IO or RS_E_VALUE (one line).
 */
rs_status_t rs_calimg_load_for(const char *path, const rs_config_t *cfg, const char *engine_path, int rigid,
                               const char *what, rs_cal_t *out, rs_err_t *err);

/** Release img's bytes (safe on a zeroed or already freed img). */
void rs_calimg_free(rs_calimg_t *img);

/** RS_OK if the engine file's id equals the image's; else RS_E_VALUE with a line naming both
 * (what = the program's name, e.g. "compare"). */
rs_status_t rs_calimg_match(const rs_calimg_t *img, const char *engine_path, uint32_t engine_id,
                            const char *what, rs_err_t *err);

#endif
