/* ringsim calgen: write or inspect an estimator calibration image.  See rs_verbs.h, rs_calimg.h and
 * docs/CALIBRATION.md. */
#include <stdio.h>
#include <string.h>

#include "rs_calimg.h"
#include "rs_cli.h"
#include "rs_config.h"
#include "rs_json.h"
#include "rs_verbs.h"

#define PROG "ringsim calgen"

static const char *const g_help =
    "usage: ringsim calgen --engine FILE --out CAL [--rigid] [--quiet]\n"
    "       ringsim calgen --info CAL [--engine FILE]\n"
    "\n"
    "Build the ECU estimator's calibration for an engine (film maps, asperity, gas, kinematics and\n"
    "liner temperature tables from the reference solver, ~10 s) and write it as a versioned,\n"
    "CRC-32-protected calibration image CAL (docs/CALIBRATION.md) that `ringwear-ecu --cal CAL`\n"
    "loads and the Cortex-M4F image takes from its calibration flash section.  The image records\n"
    "the engine id (a CRC-32 of the engine file's values), the cylinder and ring count and the\n"
    "calibration layout of this build; an ECU of another layout refuses it.  One JSON object on\n"
    "stdout describes the image.\n"
    "\n"
    "  --engine FILE   engine configuration (host_sim/engines/*.ini)\n"
    "  --out CAL       the image to write (atomically)\n"
    "  --rigid         without the face deformation correction (for the rigid reference,\n"
    "                  `ringsim cycle --rigid`)\n"
    "  --info CAL      check an image and print its header; with --engine, also whether the engine\n"
    "                  file matches it (exit 1 if not)\n"
    "  --quiet         no progress on stderr\n"
    "\n" RS_CLI_HELP_EXIT;

typedef struct {
    const char *engine, *out, *info;
    int rigid, quiet;
} calgen_args_t;

static int parse(int argc, char **argv, calgen_args_t *a)
{
    rs_cli_opt_t opts[] = {RS_OPT_STR("--engine", &a->engine), RS_OPT_STR("--out", &a->out),
                           RS_OPT_STR("--info", &a->info),     RS_OPT_FLAG("--rigid", &a->rigid),
                           RS_OPT_FLAG("--quiet", &a->quiet),  RS_OPT_END};
    rs_cli_t cli = {PROG, g_help, NULL, 0, 0};
    int r;
    memset(a, 0, sizeof *a);
    if ((r = rs_cli_parse(&cli, opts, argc, argv)) != RS_CLI_GO) {
        return r;
    }
    if (a->info != NULL) {
        if (a->out != NULL || a->rigid) {
            return rs_cli_usage(PROG, "--info takes only --engine");
        }
        return RS_CLI_GO;
    }
    if (a->engine == NULL) {
        return rs_cli_usage(PROG, "missing --engine FILE");
    }
    if (a->out == NULL) {
        return rs_cli_usage(PROG, "missing --out CAL");
    }
    return RS_CLI_GO;
}

static void print_hdr(const rw_cal_img_hdr_t *h, const char *path, uint32_t bytes, int have_engine, uint32_t engine_id)
{
    rs_json_t j;
    char hex[16];
    rs_json_open(&j, stdout);
    rs_json_str(&j, "verb", "calgen");
    rs_json_str(&j, "image", path);
    rs_json_int(&j, "bytes", (long)bytes);
    rs_json_int(&j, "format_version", (long)h->version);
    (void)snprintf(hex, sizeof hex, "%08x", (unsigned)h->layout);
    rs_json_str(&j, "layout", hex);
    (void)snprintf(hex, sizeof hex, "%08x", (unsigned)h->engine_id);
    rs_json_str(&j, "engine_id", hex);
    rs_json_str(&j, "engine_name", h->engine_name);
    rs_json_int(&j, "cylinders", (long)h->n_cylinders);
    rs_json_int(&j, "rings", (long)h->n_rings);
    rs_json_int(&j, "faces", (long)h->n_faces);
    rs_json_bool(&j, "elastic", (h->flags & RW_CAL_IMG_F_RIGID) == 0u);
    (void)snprintf(hex, sizeof hex, "%08x", (unsigned)h->crc32);
    rs_json_str(&j, "crc32", hex);
    if (have_engine) {
        rs_json_bool(&j, "engine_matches", h->engine_id == engine_id);
    }
    rs_json_close(&j);
}

int rs_calgen_main(int argc, char **argv)
{
    static rs_config_t cfg; /* large; one per process */
    static rs_cal_t cal;
    calgen_args_t a;
    rs_err_t err;
    rs_status_t st;
    uint32_t bytes = 0u;
    int r = parse(argc, argv, &a);
    if (r != RS_CLI_GO) {
        return r;
    }
    if (a.engine != NULL && (st = rs_config_load(a.engine, &cfg, &err)) != RS_OK) {
        return rs_cli_error("ringsim", st, &err);
    }
    if (a.info != NULL) {
        rs_calimg_t img;
        const uint32_t id = a.engine != NULL ? rs_config_id(&cfg) : 0u;
        int match;
        if ((st = rs_calimg_read(a.info, &img, &err)) != RS_OK) {
            return rs_cli_error("ringsim", st, &err);
        }
        match = a.engine == NULL || img.hdr->engine_id == id;
        print_hdr(img.hdr, a.info, img.len, a.engine != NULL, id);
        if (!match) {
            (void)rs_calimg_match(&img, a.engine, id, PROG, &err);
            fprintf(stderr, "%s\n", err.msg);
        }
        rs_calimg_free(&img);
        return match ? RS_EXIT_OK : RS_EXIT_FAIL;
    }
    if (!a.quiet) {
        fprintf(stderr, PROG ": %s: building the calibration (film maps from the reference solver, ~10 s)\n",
                a.engine);
    }
    if ((st = rs_calgen_build_face(&cfg, !a.rigid, &cal, &err)) != RS_OK) {
        return rs_cli_error("ringsim", st, &err);
    }
    if ((st = rs_calimg_write(a.out, &cal, &cfg, a.engine, a.rigid ? RW_CAL_IMG_F_RIGID : 0u, &bytes, &err)) !=
        RS_OK) {
        return rs_cli_error("ringsim", st, &err);
    }
    {
        rs_calimg_t img;
        /* read back through the ECU's own check: what was written is what an ECU accepts */
        if ((st = rs_calimg_read(a.out, &img, &err)) != RS_OK) {
            return rs_cli_error("ringsim", st, &err);
        }
        print_hdr(img.hdr, a.out, img.len, 1, rs_config_id(&cfg));
        rs_calimg_free(&img);
    }
    if (!a.quiet) {
        fprintf(stderr, PROG ": wrote %s (%u bytes)\n", a.out, (unsigned)bytes);
    }
    return RS_EXIT_OK;
}
