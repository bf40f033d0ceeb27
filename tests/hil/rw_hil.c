/*
 * rw_hil: the HIL tests' own peer on the bus (hosted; runs in the QEMU guest).
 *   rw_hil play ...                 the bus player (host_sim/bus/rs_play.c, = `ringsim play`)
 *   rw_hil service ...              the service tester (host_sim/bus/rs_service.c, = `ringsim service`)
 *   rw_hil inject --can IF KIND N   N crafted pressure frames with one fault each:
 *        crc | repeat | jump | dlc | foreign | na | badfield
 *   rw_hil diag --can IF            request DIAG from the ECU, print `diag NAME VALUE`
 *   rw_hil sync --can IF N          flow control for senders without it (canplayer): request
 *                                   DIAG until the ECU's rx_frames counter reaches N + 1 (N
 *                                   frames sent before, and this request); print it
 * Options and exit codes: rs_cli.h (docs/CLI.md): 0 done, 1 the ECU did not
 * answer as expected, 2 usage, 3 the interface cannot be opened or written.
 */
#define _DEFAULT_SOURCE 1
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "rs_cli.h"
#include "rs_play.h"
#include "rs_service.h"
#include "rw_app.h"
#include "rw_proto.h"
#include "socketcan.h"

static uint64_t now_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000u + (uint64_t)ts.tv_nsec / 1000u;
}

static int open_can(rw_socketcan_t *sc, rw_hal_can_t *can, const char *iface)
{
    int rc = rw_socketcan_open(sc, iface, 0);
    if (rc != 0) {
        fprintf(stderr, "rw_hil: %s: %s\n", iface, strerror(-rc));
        return -1;
    }
    rw_socketcan_hal(sc, can);
    return 0;
}

static int send_retry(rw_hal_can_t *can, const rw_can_frame_t *f)
{
    int i;
    for (i = 0; i < 10000; ++i) {
        int r = can->send(can->ctx, f);
        if (r == RW_OK) {
            return 0;
        }
        if (r != RW_E_FULL) {
            return -1;
        }
        (void)can->wait(can->ctx, 100u);
    }
    return -1;
}

static int cmd_inject(const char *iface, const char *kind, long n)
{
    rw_socketcan_t sc;
    rw_hal_can_t can;
    long i;
    uint8_t ctr = 0;
    if (open_can(&sc, &can, iface) != 0) {
        return RS_EXIT_IO;
    }
    for (i = 0; i < n; ++i) {
        rw_msg_pcyl_t m;
        rw_can_frame_t f;
        uint8_t sa = RW_SA_ENGINE;
        memset(&m, 0, sizeof m);
        m.crank0_raw = (uint16_t)((i * 100) % 36000);
        m.step_code = 2;
        m.n_slots = 2;
        m.counter = ctr;
        m.p_raw[0] = m.p_raw[1] = 60000u; /* 30 MPa: an estimator range reject if it ever got through */
        if (strcmp(kind, "jump") == 0) {
            ctr = (uint8_t)((ctr + 7u) % 15u);
        } else if (strcmp(kind, "repeat") != 0) {
            ctr = (uint8_t)((ctr + 1u) % 15u);
        }
        if (strcmp(kind, "na") == 0) {
            m.p_raw[0] = m.p_raw[1] = 0xFFFFu;
        }
        if (strcmp(kind, "foreign") == 0) {
            sa = 0x33u;
        }
        (void)rw_proto_enc_pcyl(&m, 0, sa, &f);
        if (strcmp(kind, "crc") == 0) {
            f.data[0] ^= 0x5Au;
        } else if (strcmp(kind, "dlc") == 0) {
            f.len = (uint8_t)(1 + i % 7);
        } else if (strcmp(kind, "badfield") == 0) {
            f.data[1] &= 0x0Fu; /* step code 0, CRC recomputed: a sender bug, not corruption */
            f.data[0] = rw_e2e_crc(RW_DATAID_PCYL, f.data, 8u);
        } else if (strcmp(kind, "repeat") != 0 && strcmp(kind, "jump") != 0 && strcmp(kind, "na") != 0 &&
                   strcmp(kind, "foreign") != 0) {
            fprintf(stderr, "rw_hil inject: unknown kind '%s'\n", kind);
            rw_socketcan_close(&sc);
            return RS_EXIT_USAGE;
        }
        if (send_retry(&can, &f) != 0) {
            fprintf(stderr, "rw_hil inject: send failed (%d)\n", sc.last_errno);
            rw_socketcan_close(&sc);
            return RS_EXIT_IO;
        }
    }
    rw_socketcan_close(&sc);
    printf("inject %s %ld\n", kind, n);
    return 0;
}

static int cmd_diag(const char *iface)
{
    rw_socketcan_t sc;
    rw_hal_can_t can;
    rw_can_frame_t f;
    uint32_t val[RW_DIAG_N_ALL];
    uint8_t seen[RW_DIAG_N_ALL];
    uint64_t end;
    uint64_t t_all = 0;
    unsigned i;
    unsigned nseen = 0;
    if (open_can(&sc, &can, iface) != 0) {
        return RS_EXIT_IO;
    }
    memset(seen, 0, sizeof seen);
    (void)rw_proto_enc_request(RW_PGN_DIAG, RW_SA_RINGWEAR, 0xF9u, &f);
    if (send_retry(&can, &f) != 0) {
        rw_socketcan_close(&sc);
        return RS_EXIT_IO;
    }
    /* the request is answered after every frame queued before it; keep the newest value of each
     * counter and stop 300 ms after the last one was first seen (periodic frames sent while the ECU
     * was still working through a backlog carry older values) */
    end = now_us() + 3000000u;
    while (now_us() < end && (nseen < 33u || now_us() < t_all + 300000u)) {
        rw_msg_diag_t d;
        if (can.recv(can.ctx, &f) != 1) {
            (void)can.wait(can.ctx, 5000u);
            continue;
        }
        if ((f.flags & RW_CAN_F_EXT) && RW_J1939_PGN(f.id) == RW_PGN_DIAG && rw_proto_dec_diag(&f, &d) == RW_OK &&
            d.index < RW_DIAG_N_ALL) {
            if (!seen[d.index] && rw_app_diag_name(d.index) != NULL) {
                nseen++;
                if (nseen == 33u) {
                    t_all = now_us();
                }
            }
            seen[d.index] = 1;
            val[d.index] = d.value;
        }
    }
    for (i = 0; i < RW_DIAG_N_ALL; ++i) {
        if (seen[i] && rw_app_diag_name(i) != NULL) {
            printf("diag %s %lu\n", rw_app_diag_name(i), (unsigned long)val[i]);
        }
    }
    rw_socketcan_close(&sc);
    return nseen == 33u ? 0 : 1;
}

static int cmd_sync(const char *iface, unsigned long n)
{
    rw_socketcan_t sc;
    rw_hal_can_t can;
    rw_can_frame_t req, f;
    uint64_t t_req, end;
    unsigned long seen = 0;
    unsigned long tries = 1;
    if (open_can(&sc, &can, iface) != 0) {
        return RS_EXIT_IO;
    }
    (void)rw_proto_enc_request(RW_PGN_DIAG, RW_SA_RINGWEAR, 0xF9u, &req);
    if (send_retry(&can, &req) != 0) {
        rw_socketcan_close(&sc);
        return RS_EXIT_IO;
    }
    t_req = now_us();
    end = t_req + 120000000u;
    while (seen < n + 1u && now_us() < end) {
        rw_msg_diag_t d;
        if (now_us() > t_req + 1000000u) { /* no answer for 1 s: ask again (counted too) */
            if (send_retry(&can, &req) == 0) {
                tries++;
            }
            t_req = now_us();
        }
        if (can.recv(can.ctx, &f) != 1) {
            (void)can.wait(can.ctx, 5000u);
            continue;
        }
        if ((f.flags & RW_CAN_F_EXT) && RW_J1939_PGN(f.id) == RW_PGN_DIAG && rw_proto_dec_diag(&f, &d) == RW_OK &&
            d.index == RW_DIAG_RX_FRAMES && d.value > seen) {
            seen = d.value;
        }
    }
    rw_socketcan_close(&sc);
    printf("sync rx_frames %lu want %lu requests %lu\n", seen, n + 1u, tries);
    return seen >= n + 1u ? 0 : 1;
}

#define PROG "rw_hil"

static const char *const g_help =
    "usage: rw_hil play ...                 the bus player (= ringsim play; rw_hil play --help)\n"
    "       rw_hil service ...              the service tester (= ringsim service)\n"
    "       rw_hil inject --can IF KIND N   N crafted pressure frames with one fault each, KIND one of\n"
    "                                       crc, repeat, jump, dlc, foreign, na, badfield\n"
    "       rw_hil diag --can IF            request DIAG from the ECU, print `diag NAME VALUE`\n"
    "       rw_hil sync --can IF N          request DIAG until the ECU's rx_frames reaches N + 1\n"
    "The HIL tests' own peer on the bus (tests/hil).\n"
    "\n" RS_CLI_HELP_EXIT;

/* the sub-commands with --can IF and positional arguments: inject, diag, sync */
static int cmd_can(const char *cmd, int argc, char **argv)
{
    static const char *const kinds = "crc|repeat|jump|dlc|foreign|na|badfield";
    char prog[32];
    const char *iface = NULL;
    const char *pos[2] = {NULL, NULL};
    const int want = strcmp(cmd, "inject") == 0 ? 2 : (strcmp(cmd, "sync") == 0 ? 1 : 0);
    rs_cli_opt_t opts[] = {RS_OPT_STR("--can", &iface), RS_OPT_END};
    rs_cli_t cli = {prog, g_help, pos, 2, 0};
    long n;
    int r;
    snprintf(prog, sizeof prog, PROG " %s", cmd);
    if ((r = rs_cli_parse(&cli, opts, argc, argv)) != RS_CLI_GO) {
        return r;
    }
    if (iface == NULL || cli.n_pos != want) {
        return rs_cli_usage(prog, "expected --can IF%s", want == 2 ? " KIND N" : (want == 1 ? " N" : ""));
    }
    if (strcmp(cmd, "diag") == 0) {
        return cmd_diag(iface);
    }
    if (strcmp(cmd, "sync") == 0) {
        return rs_cli_long(prog, "N", pos[0], 0, 2147483646L, &n) != 0 ? RS_EXIT_USAGE
                                                                          : cmd_sync(iface, (unsigned long)n);
    }
    {
        const char *p = kinds;
        size_t len = strlen(pos[0]);
        int found = 0;
        while (*p != '\0' && !found) {
            const char *bar = strchr(p, '|');
            size_t l = bar != NULL ? (size_t)(bar - p) : strlen(p);
            found = l == len && strncmp(p, pos[0], len) == 0;
            p = bar != NULL ? bar + 1 : p + l;
        }
        if (!found) {
            fprintf(stderr, "%s: KIND: expected one of %s, got '%s'\n", prog, kinds, pos[0]);
            return RS_EXIT_USAGE;
        }
    }
    if (rs_cli_long(prog, "N", pos[1], 1, 10000000L, &n) != 0) {
        return RS_EXIT_USAGE;
    }
    return cmd_inject(iface, pos[0], n);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        return rs_cli_usage(PROG, "missing command");
    }
    if (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0) {
        fputs(g_help, stdout);
        return fflush(stdout) == 0 ? RS_EXIT_OK : RS_EXIT_IO;
    }
    if (strcmp(argv[1], "--version") == 0) {
        printf(PROG " %s\n", RS_CLI_VERSION);
        return fflush(stdout) == 0 ? RS_EXIT_OK : RS_EXIT_IO;
    }
    if (strcmp(argv[1], "play") == 0) {
        return rs_play_cmd(PROG " play", argc - 1, argv + 1);
    }
    if (strcmp(argv[1], "service") == 0) {
        return rs_service_cmd(PROG " service", argc - 1, argv + 1);
    }
    if (strcmp(argv[1], "inject") == 0 || strcmp(argv[1], "diag") == 0 || strcmp(argv[1], "sync") == 0) {
        return cmd_can(argv[1], argc - 1, argv + 1);
    }
    return rs_cli_usage(PROG, "unknown command '%s'", argv[1]);
}
