/*
 * build/ringwear-ecu --can IFACE [--nvm FILE [--key-file F] [--commit-cycles N]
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
 * comes from /dev/urandom.
 *
 * SIGINT / SIGTERM end it cleanly (a shutdown request: the record is
 * committed); SIGUSR1 prints the counters.  On exit it prints every
 * diagnostic counter as `diag INDEX NAME VALUE` on stdout, and with --nvm
 * `nvm KEY VALUE` lines (record sequence, commits, errors).
 * Exit status: 0 after a signal, 2 on a usage error, 3 when the interface
 * cannot be opened, 4 when the configuration is refused.
 */
#define _DEFAULT_SOURCE 1
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nvm_file.h"
#include "rs_service.h"
#include "rw_app.h"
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
    printf("state %u faults 0x%02x\n", (unsigned)app->state, (unsigned)app->faults_active);
    if (app->svc != NULL) {
        const rw_svc_t *s = app->svc;
        printf("nvm record_seq %lu commits %lu commit_errors %lu valid %lu corrupt %lu torn %lu fault %d\n",
               (unsigned long)s->nvm.seq, (unsigned long)s->cnt[RW_SVC_CNT_COMMITS],
               (unsigned long)s->cnt[RW_SVC_CNT_COMMIT_ERRORS], (unsigned long)s->nvm.diag.valid,
               (unsigned long)s->nvm.diag.corrupt, (unsigned long)s->nvm.diag.torn, rw_svc_fault(s));
    }
    fflush(stdout);
}

static int usage(void)
{
    fputs("usage: ringwear-ecu --can IFACE [--nvm FILE [--key-file F] [--commit-cycles N]\n"
          "                    [--svc-times D,L,G]] [--fd] [--quiet] [--timeouts P,S,E]\n"
          "Run the ringwear ECU loop on a SocketCAN interface (see docs/PROTOCOL.md).\n"
          "  --can IFACE  interface, e.g. vcan0 or can0\n"
          "  --nvm FILE   the wear record's flash image (2 x 16 KiB; created erased; docs/NVM.md)\n"
          "  --key-file F the per-ECU service key, hex (16..64 bytes); without it the table is\n"
          "               read-only over CAN\n"
          "  --commit-cycles N  commit the record every N engine cycles (default 31500 = 1 h)\n"
          "  --svc-times D,L,G  first failure delay, lockout and challenge gap in ms (default\n"
          "               1000,900000,1000; the HIL test shortens them)\n"
          "  --fd         accept CAN FD pressure frames (interface MTU 72)\n"
          "  --quiet      no start-up line\n"
          "  --timeouts P,S,E  input supervision timeouts in ms (pressure, EEC1, ET1; default\n"
          "               50,100,3000).  They are wall-clock: the HIL tests that compare counts\n"
          "               lengthen them so that a CPU-starved emulated guest cannot trip them\n",
          stderr);
    return 2;
}

int main(int argc, char **argv)
{
    static rw_app_t app; /* all firmware state, static as on the target */
    static rw_est_model_t model; /* gas network, rings, wear table */
    static rw_app_cfg_t cfg;
    rw_socketcan_t sc;
    rw_hal_can_t can;
    rw_hal_time_t tm;
    const char *iface = NULL;
    const char *nvm = NULL;
    const char *keyf = NULL;
    const char *svc_times = NULL;
    long commit_cycles = 0;
    static rw_svc_t svc;
    static rw_svc_cfg_t svc_cfg;
    rw_nvm_file_t nf;
    rw_hal_nvm_t nvm_hal;
    rw_svc_entropy_t ent;
    uint8_t key[RW_SVC_KEY_MAX];
    size_t key_len = 0;
    FILE *urandom = NULL;
    int want_fd = 0;
    const char *timeouts = NULL;
    int quiet = 0;
    int i;
    int rc;
    struct sigaction sa;
    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--can") == 0 && i + 1 < argc) {
            iface = argv[++i];
        } else if (strcmp(argv[i], "--nvm") == 0 && i + 1 < argc) {
            nvm = argv[++i];
        } else if (strcmp(argv[i], "--key-file") == 0 && i + 1 < argc) {
            keyf = argv[++i];
        } else if (strcmp(argv[i], "--svc-times") == 0 && i + 1 < argc) {
            svc_times = argv[++i];
        } else if (strcmp(argv[i], "--commit-cycles") == 0 && i + 1 < argc) {
            commit_cycles = strtol(argv[++i], NULL, 10);
            if (commit_cycles < 1) {
                return usage();
            }
        } else if (strcmp(argv[i], "--fd") == 0) {
            want_fd = 1;
        } else if (strcmp(argv[i], "--timeouts") == 0 && i + 1 < argc) {
            timeouts = argv[++i];
        } else if (strcmp(argv[i], "--quiet") == 0) {
            quiet = 1;
        } else {
            return usage();
        }
    }
    if (iface == NULL || ((keyf != NULL || svc_times != NULL || commit_cycles != 0) && nvm == NULL)) {
        return usage();
    }
    rw_svc_cfg_default(&svc_cfg);
    if (commit_cycles > 0) {
        svc_cfg.commit_every_cycles = (uint32_t)commit_cycles;
    }
    if (svc_times != NULL) {
        unsigned long d, l, g;
        char extra;
        if (sscanf(svc_times, "%lu,%lu,%lu%c", &d, &l, &g, &extra) != 3 || d > 60000ul || l > 3600000ul ||
            g > 60000ul || l < 1ul) {
            return usage();
        }
        svc_cfg.delay_base_us = (uint32_t)(d * 1000ul);
        svc_cfg.lockout_us = (uint32_t)(l * 1000ul);
        svc_cfg.challenge_gap_us = (uint32_t)(g * 1000ul);
        if (svc_cfg.delay_max_us < svc_cfg.delay_base_us) {
            svc_cfg.delay_max_us = svc_cfg.delay_base_us;
        }
    }
    if (keyf != NULL && rs_service_read_key(keyf, key, sizeof key, &key_len) != 0) {
        return 2;
    }
    if (nvm != NULL && rw_nvm_file_open(&nf, nvm, 16384u, 2u, 4u) != RW_OK) {
        fprintf(stderr, "ringwear-ecu: --nvm %s: %s\n", nvm, strerror(nf.last_errno));
        return 3;
    }
    rc = rw_socketcan_open(&sc, iface, want_fd);
    if (rc != 0) {
        fprintf(stderr, "ringwear-ecu: cannot open CAN interface '%s': %s\n", iface, strerror(-rc));
        return 3;
    }
    rw_socketcan_hal(&sc, &can);
    rw_socketcan_time(&tm);
    rw_app_cfg_default(&cfg);
    if (timeouts != NULL) {
        unsigned long tp, ts, te;
        char extra;
        if (sscanf(timeouts, "%lu,%lu,%lu%c", &tp, &ts, &te, &extra) != 3 || tp > 60000ul || ts > 60000ul ||
            te > 60000ul) {
            rw_socketcan_close(&sc);
            return usage();
        }
        cfg.pcyl_timeout_us = (uint32_t)(tp * 1000ul);
        cfg.speed_timeout_us = (uint32_t)(ts * 1000ul);
        cfg.et1_timeout_us = (uint32_t)(te * 1000ul);
    }
    if (rw_selftest_run() != 0u) {
        fprintf(stderr, "ringwear-ecu: power-on self-test failed\n");
        rw_socketcan_close(&sc);
        return 4;
    }
    if (rw_app_init(&app, &cfg, &can, &tm) != RW_OK) {
        fprintf(stderr, "ringwear-ecu: configuration refused (rw_app_init)\n");
        rw_socketcan_close(&sc);
        return 4;
    }
    /* the estimator model with the calibration generated from the engine file at build time */
    if (rw_est_model_init(&model, &rw_cal_study) != RW_OK || rw_est_attach(&app.est, &model) != RW_OK) {
        fprintf(stderr, "ringwear-ecu: estimator calibration refused (rw_est_model_init)\n");
        rw_socketcan_close(&sc);
        return 4;
    }
    if (nvm != NULL) {
        rw_status_t st;
        urandom = fopen("/dev/urandom", "rb");
        ent.ctx = urandom;
        ent.fill = urandom != NULL ? urandom_fill : NULL;
        rw_nvm_file_hal(&nf, &nvm_hal);
        st = rw_svc_init(&svc, &svc_cfg, &nvm_hal, key_len > 0 ? key : NULL, (uint32_t)key_len, &ent,
                         tm.now_us(tm.ctx));
        memset(key, 0, sizeof key);
        if (st == RW_E_CONFIG || st == RW_E_ARG) {
            fprintf(stderr, "ringwear-ecu: service configuration refused (rw_svc_init)\n");
            rw_socketcan_close(&sc);
            return 4;
        }
        if (st != RW_OK) {
            fprintf(stderr, "ringwear-ecu: --nvm %s: no valid wear record (%lu corrupt, %lu torn slots): empty table, "
                            "DM1 SPN 520196\n", nvm, (unsigned long)svc.nvm.diag.corrupt, (unsigned long)svc.nvm.diag.torn);
        } else if (!quiet) {
            fprintf(stderr, "ringwear-ecu: --nvm %s: %s (record %lu)\n", nvm,
                    (svc.flags & RW_SVC_F_LOADED) ? "wear record loaded" : "blank, empty table",
                    (unsigned long)svc.nvm.seq);
        }
        rw_app_attach_svc(&app, &svc);
    }
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    (void)sigaction(SIGINT, &sa, NULL);
    (void)sigaction(SIGTERM, &sa, NULL);
    (void)sigaction(SIGUSR1, &sa, NULL);
    if (!quiet) {
        fprintf(stderr, "ringwear-ecu: on %s (CAN FD %s), source address 0x%02X\n", iface,
                sc.fd_frames ? "on" : "off", (unsigned)cfg.sa);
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
