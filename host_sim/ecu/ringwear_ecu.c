/*
 * build/ringwear-ecu --can IFACE [--nvm FILE [--nvm-init] [--key-file F] [--commit-cycles N]
 *                    [--svc-times DELAY_MS,LOCKOUT_MS,GAP_MS]] [--fd] [--quiet]
 *                    [--timeouts PCYL_MS,SPEED_MS,ET1_MS]
 *
 * The ECU firmware loop (firmware/app/rw_app.c, unchanged) on a Linux SocketCAN
 * interface: hal/posix/socketcan.c is the CAN HAL and CLOCK_MONOTONIC the time
 * source.  Between polls it waits on the socket (at most until the next
 * scheduled transmission, <= 10 ms), so it uses no CPU when the bus is idle.
 *
 * --nvm FILE keeps the wear record (firmware/store/rw_svc, docs/NVM.md) in FILE
 * (hal/posix/nvm_file.c: 2 pages x 16 KiB, 4-byte program unit, as STM32F405
 * sectors 1-2), and --key-file the per-ECU service key (hex, 16..64 bytes)
 * that CLEAR / WRITE / REBASE over CAN need; entropy for the challenges
 * comes from /dev/urandom.  A missing, empty or erased FILE is not started
 * from zero silently (a typo in the path would do that): it needs
 * --nvm-init, which is refused on a file that holds anything else.
 *
 * SIGINT / SIGTERM end it cleanly (a shutdown request: the record is
 * committed); SIGUSR1 prints the counters.  On exit it prints every
 * diagnostic counter as `diag INDEX NAME VALUE` on stdout, and with --nvm
 * `nvm KEY VALUE` lines (record sequence, commits, errors).
 * Exit codes (rs_cli.h, docs/CLI.md): 0 after a signal, 1 when the self-test,
 * the configuration, the key file's contents or the record (blank without
 * --nvm-init, or not blank with it) are refused, 2 on a usage error, 3 when
 * the interface, the --nvm file or the key file cannot be opened or read.
 */
#define _DEFAULT_SOURCE 1
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "nvm_file.h"
#include "rs_cli.h"
#include "rs_keyfile.h"
#include "rw_app.h"
#include "rs_calimg.h"
#include "rw_cal_study.h"
#include "rw_selftest.h"
#include "rw_svc.h"
#include "socketcan.h"

static volatile sig_atomic_t g_stop;
static volatile sig_atomic_t g_dump;

static void on_signal(int s)
{
    if (s == SIGUSR1) {
        g_dump = 1;
    } else {
        g_stop = 1;
    }
}

static int urandom_fill(void *ctx, uint8_t *buf, uint32_t len)
{
    FILE *f = (FILE *)ctx;
    return (f != NULL && fread(buf, 1, len, f) == len) ? RW_OK : RW_E_IO;
}

static void dump(const rw_app_t *app)
{
    unsigned i;
    for (i = 0; i < RW_DIAG_N_ALL; ++i) {
        const char *name = rw_app_diag_name(i);
        if (name != NULL) {
            printf("diag %u %s %lu\n", i, name, (unsigned long)rw_app_diag_value(app, i));
        }
    }
    for (i = 1; app->cfg != NULL && i < app->cfg->n_cyl; ++i) { /* the other cylinders' own counters */
        unsigned j;
        for (j = 0; j < RW_DIAG_N_ALL; ++j) {
            if (rw_app_diag_per_cyl(j) && rw_app_diag_name(j) != NULL) {
                printf("cyl %u diag %u %s %lu\n", i + 1u, j, rw_app_diag_name(j),
                       (unsigned long)rw_app_diag_value_cyl(app, i, j));
            }
        }
    }
    for (i = 0; app->cfg != NULL && app->cfg->n_cyl > 1u && i < app->cfg->n_cyl; ++i) {
        printf("cyl %u faults 0x%05x\n", i + 1u, (unsigned)app->cyl[i].faults_active);
    }
    printf("state %u faults 0x%02x\n", (unsigned)app->state, (unsigned)app->faults_active);
    printf("address sa 0x%02X claim_state %u claims %u lost %u\n", (unsigned)app->sa, (unsigned)app->ac_state,
           (unsigned)app->ac_claims, (unsigned)app->ac_lost);
    if (app->svc != NULL) {
        const rw_svc_t *s = app->svc;
        printf("nvm record_seq %lu commits %lu commit_errors %lu valid %lu corrupt %lu torn %lu fault %d\n",
               (unsigned long)s->nvm.seq, (unsigned long)s->cnt[RW_SVC_CNT_COMMITS],
               (unsigned long)s->cnt[RW_SVC_CNT_COMMIT_ERRORS], (unsigned long)s->nvm.diag.valid,
               (unsigned long)s->nvm.diag.corrupt, (unsigned long)s->nvm.diag.torn, rw_svc_fault(s));
    }
    fflush(stdout);
}

#define PROG "ringwear-ecu"

static const char *const g_help =
    "usage: ringwear-ecu --can IFACE [--cal CAL] [--sa ADDR] [--identity N | --name HEX] [--engine-sa ADDR]\n"
    "                    [--pcyl-sa ADDR] [--cylinders N] [--nvm FILE [--nvm-init] [--key-file F] [--commit-cycles N]\n"
    "                    [--svc-times D,L,G]] [--fd] [--quiet] [--timeouts P,S,E]\n"
    "Run the ringwear ECU loop on a SocketCAN interface (see docs/PROTOCOL.md).\n"
    "  --can IFACE  interface, e.g. vcan0 or can0\n"
    "  --cal CAL    the estimator's calibration image (`ringsim calgen --engine FILE --out CAL`,\n"
    "               docs/CALIBRATION.md); refused when its format, layout, CRC or ring count does\n"
    "               not match this build.  Default: the study engine's, built in\n"
    "  --sa ADDR    preferred source address, 0..253 (default 160 = 0xA0), claimed at start (J1939-81\n"
    "               address claim, PGN 60928; nothing else is sent in the 250 ms after a claim); lost to\n"
    "               a lower NAME, the ECU moves to a free address of 128..247 (arbitrary address capable)\n"
    "  --identity N the NAME's identity number, 0..2097151: unique per unit (its serial number) so that\n"
    "               two monitors on one bus have different NAMEs (docs/INSTALL.md)\n"
    "  --name HEX   the whole 64-bit NAME (J1939-81; hex, e.g. 0xC000FF0000000007: the default with identity 7), instead of --identity\n"
    "  --engine-sa ADDR  the only source of EEC1, ET1 and IC1 (default 0, engine #1)\n"
    "  --pcyl-sa ADDR    the only source of the cylinder pressure (default 0; a separate\n"
    "               pressure-indicating unit has its own address)\n"
    "  --cylinders N  cylinders estimated, 1..20: the pressure of cylinders 1..N (PCYL PGN 0xFF40 +\n"
    "               cylinder - 1), each with its own estimator and wear table on the one calibration.\n"
    "               Default: every cylinder of the calibration's engine (its [engine] cylinders); a\n"
    "               cylinder without pressure is a fault (DM1 SPN 520192)\n"
    "  --nvm FILE   the wear record's flash image (2 x 16 KiB; docs/NVM.md); it must hold a\n"
    "               record: a missing, empty or erased FILE is refused\n"
    "  --nvm-init   start a new, empty record in FILE (created when missing); refused when\n"
    "               FILE holds anything but erased flash.  Logged in the record (event INIT)\n"
    "  --key-file F the per-ECU service key, hex (16..64 bytes); without it the table is\n"
    "               read-only over CAN\n"
    "  --commit-cycles N  commit the record every N engine cycles, >= 1 (default 31500 = 1 h)\n"
    "  --svc-times D,L,G  first failure delay, lockout and challenge gap in ms (default\n"
    "               1000,900000,1000; the HIL test shortens them)\n"
    "  --fd         accept CAN FD pressure frames (interface MTU 72)\n"
    "  --quiet      no start-up line\n"
    "  --timeouts P,S,E  input supervision timeouts in ms (pressure, EEC1, ET1; default\n"
    "               50,100,3000).  They are wall-clock: the HIL tests that compare counts\n"
    "               lengthen them so that a CPU-starved emulated guest cannot trip them\n"
    "SIGINT / SIGTERM end it (the record is committed), SIGUSR1 prints the counters.\n"
#if defined(RW_APP_BENCH_BUILD) && RW_APP_BENCH_BUILD
    "  --bench S    BENCH BUILD ONLY: the time check off for S seconds (1..86400), so that a\n"
    "               test may play faster than real time; the product has no such option\n"
#endif
    "\n"
    "exit status: 0 ended by a signal, 1 the self-test, the configuration, the calibration\n"
    "image, the key file's contents or the record were refused (blank without --nvm-init, not\n"
    "blank with it), 2 usage error, 3 I/O error (the CAN interface, the --cal, --nvm or --key-file\n"
    "file cannot be opened or read, or does not exist without --nvm-init); docs/CLI.md\n";

/* the command line */
typedef struct {
    const char *iface, *nvm, *keyf, *svc_times, *timeouts, *cal, *name;
    int commit_cycles, want_fd, quiet, nvm_init, bench_s, sa, identity, engine_sa, pcyl_sa, cylinders;
} ecu_args_t;

/* the calibration in use: the built-in one, or the --cal image (owned here for the process) */
static rs_calimg_t g_cal_img;
static const rw_cal_t *g_cal = &rw_cal_study;

static int parse(int argc, char **argv, ecu_args_t *a, rw_app_cfg_t *cfg, rw_svc_cfg_t *svc_cfg)
{
    static const unsigned long t_lo[3] = {0ul, 0ul, 0ul}, t_hi[3] = {60000ul, 60000ul, 60000ul};
    static const unsigned long s_lo[3] = {0ul, 1ul, 0ul}, s_hi[3] = {60000ul, 3600000ul, 60000ul};
    rs_cli_opt_t opts[] = {RS_OPT_STR("--can", &a->iface),
                           RS_OPT_STR("--cal", &a->cal),
                           RS_OPT_INT("--sa", &a->sa, 0, 253),
                           RS_OPT_INT("--identity", &a->identity, 0, 2097151L),
                           RS_OPT_STR("--name", &a->name),
                           RS_OPT_INT("--engine-sa", &a->engine_sa, 0, 253),
                           RS_OPT_INT("--pcyl-sa", &a->pcyl_sa, 0, 253),
                           RS_OPT_INT("--cylinders", &a->cylinders, 1, (long)RW_APP_MAX_CYL),
                           RS_OPT_STR("--nvm", &a->nvm),
                           RS_OPT_FLAG("--nvm-init", &a->nvm_init),
                           RS_OPT_STR("--key-file", &a->keyf),
                           RS_OPT_STR("--svc-times", &a->svc_times),
                           RS_OPT_INT("--commit-cycles", &a->commit_cycles, 1, 2147483647L),
                           RS_OPT_FLAG("--fd", &a->want_fd),
                           RS_OPT_STR("--timeouts", &a->timeouts),
                           RS_OPT_FLAG("--quiet", &a->quiet),
#if defined(RW_APP_BENCH_BUILD) && RW_APP_BENCH_BUILD
                           RS_OPT_INT("--bench", &a->bench_s, 1, 86400L),
#endif
                           RS_OPT_END};
    rs_cli_t cli = {PROG, g_help, NULL, 0, 0};
    unsigned long v[3];
    int r;
    memset(a, 0, sizeof *a);
    rw_svc_cfg_default(svc_cfg);
    if ((r = rs_cli_parse(&cli, opts, argc, argv)) != RS_CLI_GO) {
        return r;
    }
    if (a->cal != NULL) {
        rs_err_t err;
        rs_status_t st = rs_calimg_read(a->cal, &g_cal_img, &err);
        if (st != RS_OK) {
            return rs_cli_error(PROG, st, &err);
        }
        g_cal = g_cal_img.cal;
    }
    rw_app_cfg_default(cfg, g_cal);
    if (rs_cli_given(opts, "--sa")) {
        cfg->sa = (uint8_t)a->sa;
    }
    if (rs_cli_given(opts, "--engine-sa")) {
        cfg->engine_sa = (uint8_t)a->engine_sa;
    }
    if (rs_cli_given(opts, "--pcyl-sa")) {
        cfg->pcyl_sa = (uint8_t)a->pcyl_sa;
    }
    {
        /* every cylinder of the engine unless told (the image header's count; the built-in one's) */
        const unsigned n_eng = a->cal != NULL ? g_cal_img.hdr->n_cylinders : rw_cal_study_img.hdr.n_cylinders;
        if (rs_cli_given(opts, "--cylinders")) {
            if ((unsigned)a->cylinders > n_eng) {
                return rs_cli_usage(PROG, "--cylinders %d: the calibration's engine has %u", a->cylinders, n_eng);
            }
            cfg->n_cyl = (uint8_t)a->cylinders;
        } else {
            cfg->n_cyl = (uint8_t)(n_eng < RW_APP_MAX_CYL ? n_eng : RW_APP_MAX_CYL);
        }
    }
    if (a->name != NULL && rs_cli_given(opts, "--identity")) {
        return rs_cli_usage(PROG, "--identity and --name exclude each other");
    }
    if (a->name != NULL) {
        char *end = NULL;
        unsigned long long nv;
        errno = 0;
        nv = strtoull(a->name, &end, 16);
        if (errno != 0 || end == a->name || *end != '\0') {
            return rs_cli_usage(PROG, "--name: expected a 64-bit hex NAME, got '%s'", a->name);
        }
        cfg->name = (uint64_t)nv;
    } else if (rs_cli_given(opts, "--identity")) {
        rw_j1939_name_t n;
        rw_j1939_name_unpack(cfg->name, &n);
        n.identity = (uint32_t)a->identity;
        cfg->name = rw_j1939_name_pack(&n);
    }
    if (cfg->sa == cfg->engine_sa || cfg->sa == cfg->pcyl_sa) {
        return rs_cli_usage(PROG, "--sa %u is an input source's address (--engine-sa / --pcyl-sa)", (unsigned)cfg->sa);
    }
    if (a->iface == NULL) {
        return rs_cli_usage(PROG, "missing --can IFACE");
    }
    if ((a->keyf != NULL || a->svc_times != NULL || a->commit_cycles != 0 || a->nvm_init) && a->nvm == NULL) {
        return rs_cli_usage(PROG, "--nvm-init, --key-file, --svc-times and --commit-cycles need --nvm FILE");
    }
    if (a->commit_cycles > 0) {
        svc_cfg->commit_every_cycles = (uint32_t)a->commit_cycles;
    }
    if (a->svc_times != NULL) {
        if (rs_cli_ulong_tuple(PROG, "--svc-times", "D,L,G", a->svc_times, 3, s_lo, s_hi, v) != 0) {
            return RS_EXIT_USAGE;
        }
        svc_cfg->delay_base_us = (uint32_t)(v[0] * 1000ul);
        svc_cfg->lockout_us = (uint32_t)(v[1] * 1000ul);
        svc_cfg->challenge_gap_us = (uint32_t)(v[2] * 1000ul);
        if (svc_cfg->delay_max_us < svc_cfg->delay_base_us) {
            svc_cfg->delay_max_us = svc_cfg->delay_base_us;
        }
    }
    if (a->timeouts != NULL) {
        if (rs_cli_ulong_tuple(PROG, "--timeouts", "P,S,E", a->timeouts, 3, t_lo, t_hi, v) != 0) {
            return RS_EXIT_USAGE;
        }
        cfg->pcyl_timeout_us = (uint32_t)(v[0] * 1000ul);
        cfg->speed_timeout_us = (uint32_t)(v[1] * 1000ul);
        cfg->et1_timeout_us = (uint32_t)(v[2] * 1000ul);
    }
    return RS_CLI_GO;
}

/* open --nvm FILE and mount its record into svc (before the bus: a record that is refused
 * stops the program before it sends anything).  A blank store starts only with --nvm-init,
 * and --nvm-init only on a blank one.  RS_CLI_GO or the exit code. */
static int record_open(const ecu_args_t *a, rw_nvm_file_t *nf, rw_svc_t *svc, const rw_svc_cfg_t *cfg,
                       const uint8_t *key, size_t key_len, const rw_svc_entropy_t *ent, const rw_hal_time_t *tm)
{
    struct stat sb;
    rw_hal_nvm_t hal;
    rw_status_t st;
    memset(&sb, 0, sizeof sb); /* read below for the message even when stat failed */
    if (stat(a->nvm, &sb) != 0 && errno == ENOENT && !a->nvm_init) {
        fprintf(stderr, PROG ": --nvm %s: no such file; a new wear record is started only with --nvm-init\n",
                a->nvm);
        return RS_EXIT_IO;
    }
    if (rw_nvm_file_open(nf, a->nvm, 16384u, 2u, 4u) != RW_OK) {
        fprintf(stderr, PROG ": --nvm %s: %s\n", a->nvm, strerror(nf->last_errno));
        return RS_EXIT_IO;
    }
    rw_nvm_file_hal(nf, &hal);
    st = rw_svc_init(svc, cfg, &hal, key_len > 0 ? key : NULL, (uint32_t)key_len, ent, tm->now_us(tm->ctx));
    if (st == RW_E_CONFIG || st == RW_E_ARG) {
        fprintf(stderr, PROG ": service configuration refused (rw_svc_init)\n");
    } else if (st == RW_E_EMPTY && !a->nvm_init) {
        fprintf(stderr, PROG ": --nvm %s: holds no wear record (%s); a new one is started only with --nvm-init\n",
                a->nvm, nf->created ? "created" : sb.st_size == 0 ? "empty file" : "erased");
    } else if (st != RW_E_EMPTY && a->nvm_init) {
        fprintf(stderr, PROG ": --nvm-init: %s is not blank (%s, record %lu); refused: a record is never "
                "restarted by a flag\n", a->nvm, (svc->flags & RW_SVC_F_LOADED) ? "a valid record" : "written slots",
                (unsigned long)svc->nvm.seq);
    } else if (st == RW_E_EMPTY) {
        if (rw_svc_new_record(svc) == RW_OK) {
            if (!a->quiet) {
                fprintf(stderr, PROG ": --nvm %s: new wear record started (record %lu, event INIT)\n", a->nvm,
                        (unsigned long)svc->nvm.seq);
            }
            return RS_CLI_GO;
        }
        fprintf(stderr, PROG ": --nvm %s: the first commit of the new record failed: %s\n", a->nvm,
                strerror(nf->last_errno));
        rw_nvm_file_close(nf);
        return RS_EXIT_IO;
    } else {
        if (st != RW_OK) {
            fprintf(stderr, PROG ": --nvm %s: no valid wear record (%lu corrupt, %lu torn slots): empty table, reset "
                    "logged (event %lu), DM1 SPN 520196 and 520198 until a service ack\n", a->nvm,
                    (unsigned long)svc->nvm.diag.corrupt, (unsigned long)svc->nvm.diag.torn,
                    (unsigned long)svc->rec.ev_seq);
        } else if (!a->quiet) {
            fprintf(stderr, PROG ": --nvm %s: wear record loaded (record %lu, %lu unacknowledged events)\n", a->nvm,
                    (unsigned long)svc->nvm.seq, (unsigned long)rw_svc_events_unacked(svc));
        }
        return RS_CLI_GO;
    }
    rw_nvm_file_close(nf);
    return RS_EXIT_FAIL;
}

int main(int argc, char **argv)
{
    static rw_app_t app; /* all firmware state, static as on the target */
    static rw_est_model_t model[RW_APP_MAX_CYL]; /* per cylinder: gas network, rings, wear table */
    static rw_app_cfg_t cfg;
    rw_socketcan_t sc;
    rw_hal_can_t can;
    rw_hal_time_t tm;
    const char *iface = NULL;
    const char *nvm = NULL;
    static rw_svc_t svc;
    static rw_svc_cfg_t svc_cfg;
    rw_nvm_file_t nf;
    rw_svc_entropy_t ent;
    uint8_t key[RW_SVC_KEY_MAX];
    size_t key_len = 0;
    FILE *urandom = NULL;
    int quiet = 0;
    int rc;
    struct sigaction sa;
    rs_err_t err;
    rs_status_t rst;
    ecu_args_t a;
    if ((rc = parse(argc, argv, &a, &cfg, &svc_cfg)) != RS_CLI_GO) {
        return rc;
    }
    iface = a.iface;
    nvm = a.nvm;
    quiet = a.quiet;
    if (a.keyf != NULL && (rst = rs_keyfile_read(a.keyf, key, sizeof key, &key_len, &err)) != RS_OK) {
        return rs_cli_error(PROG, rst, &err);
    }
    rw_socketcan_time(&tm);
    if (nvm != NULL) {
        urandom = fopen("/dev/urandom", "rb");
        ent.ctx = urandom;
        ent.fill = urandom != NULL ? urandom_fill : NULL;
        rc = record_open(&a, &nf, &svc, &svc_cfg, key, key_len, &ent, &tm);
        memset(key, 0, sizeof key);
        if (rc != RS_CLI_GO) {
            if (urandom != NULL) {
                fclose(urandom);
            }
            return rc;
        }
    }
    rc = rw_socketcan_open(&sc, iface, a.want_fd);
    if (rc != 0) {
        fprintf(stderr, PROG ": cannot open CAN interface '%s': %s\n", iface, strerror(-rc));
        memset(key, 0, sizeof key);
        return RS_EXIT_IO;
    }
    rw_socketcan_hal(&sc, &can);
    if (rw_selftest_run() != 0u) {
        fprintf(stderr, "ringwear-ecu: power-on self-test failed\n");
        rw_socketcan_close(&sc);
        return RS_EXIT_FAIL;
    }
    if (rw_app_init(&app, &cfg, &can, &tm) != RW_OK) {
        fprintf(stderr, "ringwear-ecu: configuration refused (rw_app_init)\n");
        rw_socketcan_close(&sc);
        return RS_EXIT_FAIL;
    }
    /* an estimator model per cylinder, on the one calibration */
    for (rc = 0; rc < (int)cfg.n_cyl; ++rc) {
        if (rw_est_model_init(&model[rc], g_cal) != RW_OK || rw_est_attach(&app.cyl[rc].est, &model[rc]) != RW_OK) {
            fprintf(stderr, "ringwear-ecu: estimator calibration refused (rw_est_model_init)\n");
            rw_socketcan_close(&sc);
            return RS_EXIT_FAIL;
        }
    }
    if (nvm != NULL) {
        rw_app_attach_svc(&app, &svc);
    }
    if (a.bench_s > 0 && rw_app_bench_test(&app, (uint32_t)a.bench_s) != RW_OK) {
        fprintf(stderr, PROG ": --bench refused (rw_app_bench_test)\n");
        rw_socketcan_close(&sc);
        return RS_EXIT_FAIL;
    }
    if (a.bench_s > 0) {
        fprintf(stderr, PROG ": BENCH BUILD: time check off for %d s\n", a.bench_s);
    }
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    (void)sigaction(SIGINT, &sa, NULL);
    (void)sigaction(SIGTERM, &sa, NULL);
    (void)sigaction(SIGUSR1, &sa, NULL);
    if (!quiet) {
        fprintf(stderr, "ringwear-ecu: on %s (CAN FD %s), preferred source address 0x%02X, NAME 0x%016llX, %u cylinder%s, calibration %s\n",
                iface, sc.fd_frames ? "on" : "off", (unsigned)cfg.sa, (unsigned long long)cfg.name,
                (unsigned)cfg.n_cyl, cfg.n_cyl == 1u ? "" : "s",
                a.cal != NULL ? g_cal_img.hdr->engine_name : "built-in (study_5ring.ini)");
    }
    while (!g_stop) {
        uint32_t idle;
        (void)rw_app_poll(&app);
        if (g_dump) {
            g_dump = 0;
            dump(&app);
        }
        idle = rw_app_idle_us(&app);
        if (idle > 0u && can.wait != NULL) {
            (void)can.wait(can.ctx, idle);
        }
    }
    rw_app_shutdown(&app); /* the estimator's deferred wear into the record before it is committed */
    if (app.svc != NULL && rw_svc_shutdown(&svc) != RW_OK) { /* shutdown request: commit the record */
        fprintf(stderr, "ringwear-ecu: --nvm %s: the shutdown commit failed\n", nvm);
    }
    dump(&app);
    if (nvm != NULL) {
        rw_nvm_file_close(&nf);
    }
    if (urandom != NULL) {
        fclose(urandom);
    }
    rw_socketcan_close(&sc);
    return 0;
}
