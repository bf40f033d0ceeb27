/* Service tester (tool side of firmware/store/rw_svc).  See rs_service.h. */
#define _DEFAULT_SOURCE 1
#include "rs_service.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "rw_proto.h"
#include "rw_svc.h"
#include "socketcan.h"

typedef struct {
    rw_socketcan_t sc;
    rw_hal_can_t can;
    uint8_t sa, ecu;
    uint8_t ctr;
    uint32_t timeout_ms;
    uint8_t key[RW_SVC_KEY_MAX];
    size_t key_len;
    FILE *save;
} svc_tool_t;

static const char *const g_codes[] = {"ok", "bad_mac", "no_challenge", "delay", "locked",
                                      "bad_arg", "nvm_error", "no_key", "busy"};
static const char *const g_cnt_names[RW_SVC_CNT_N] = {
    "auth_ok", "auth_fail", "lockouts", "no_challenge", "refused", "commits", "commit_errors",
    "nvm_valid", "nvm_corrupt", "nvm_torn", "boots", "op_seq", "bad_frames"};

static uint64_t now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000u + (uint64_t)ts.tv_nsec / 1000000u;
}

int rs_service_read_key(const char *path, uint8_t *key, size_t cap, size_t *len)
{
    FILE *f = fopen(path, "r");
    int c;
    int half = -1;
    size_t n = 0;
    if (f == NULL) {
        fprintf(stderr, "service: cannot open key file '%s'\n", path);
        return -1;
    }
    while ((c = fgetc(f)) != EOF) {
        int v;
        if (isspace(c)) {
            continue;
        }
        if (!isxdigit(c) || n >= cap) {
            fclose(f);
            fprintf(stderr, "service: key file '%s': hex digits only, at most %zu bytes\n", path, cap);
            return -1;
        }
        v = isdigit(c) ? c - '0' : tolower(c) - 'a' + 10;
        if (half < 0) {
            half = v;
        } else {
            key[n++] = (uint8_t)(half * 16 + v);
            half = -1;
        }
    }
    fclose(f);
    if (half >= 0 || n < RW_SVC_KEY_MIN || n > RW_SVC_KEY_MAX) {
        fprintf(stderr, "service: key file '%s': %zu bytes, need %u..%u (an even number of hex digits)\n", path, n,
                RW_SVC_KEY_MIN, RW_SVC_KEY_MAX);
        return -1;
    }
    *len = n;
    return 0;
}

static void save_frame(svc_tool_t *t, const rw_can_frame_t *f)
{
    int i;
    if (t->save == NULL) {
        return;
    }
    fprintf(t->save, "%08X#", (unsigned)f->id);
    for (i = 0; i < f->len; ++i) {
        fprintf(t->save, "%02X", f->data[i]);
    }
    fputc('\n', t->save);
}

static int send_frame(svc_tool_t *t, const rw_can_frame_t *f)
{
    int i;
    for (i = 0; i < 1000; ++i) {
        int r = t->can.send(t->can.ctx, f);
        if (r == RW_OK) {
            return 0;
        }
        if (r != RW_E_FULL) {
            break;
        }
        (void)t->can.wait(t->can.ctx, 1000u);
    }
    fprintf(stderr, "service: send failed (%d)\n", t->sc.last_errno);
    return -1;
}

static int send_cmd(svc_tool_t *t, uint8_t type, const uint8_t body[6])
{
    rw_can_frame_t f;
    (void)rw_svc_frame(RW_PGN_SVC_CMD, t->sa, type, body, t->ctr, &f);
    t->ctr = (uint8_t)((t->ctr + 1u) % 15u);
    save_frame(t, &f);
    return send_frame(t, &f);
}

/* wait for the next SVC_RSP of one of the wanted types (mask of 1 << type); 1 = got one */
static int wait_rsp(svc_tool_t *t, uint32_t mask, uint8_t *type, uint8_t body[6], uint32_t timeout_ms)
{
    uint64_t end = now_ms() + timeout_ms;
    rw_can_frame_t f;
    while (now_ms() < end) {
        if (t->can.recv(t->can.ctx, &f) != 1) {
            (void)t->can.wait(t->can.ctx, 5000u);
            continue;
        }
        if ((f.flags & RW_CAN_F_EXT) != 0u && RW_J1939_SA(f.id) == t->ecu &&
            rw_svc_parse(&f, RW_PGN_SVC_RSP, type, body) == RW_OK && (mask & (1u << *type)) != 0u) {
            return 1;
        }
    }
    return 0;
}

static void print_result(const uint8_t b[6])
{
    unsigned code = b[1];
    printf("service result %s fails %u wait_ms %u\n", code < sizeof g_codes / sizeof g_codes[0] ? g_codes[code] : "?",
           (unsigned)(b[2] | (b[3] << 8)), 100u * (unsigned)(b[4] | (b[5] << 8)));
}

/* send the MAC frames of mac; with wait, print the RESULT and return its code (or -1) */
static int send_mac(svc_tool_t *t, const uint8_t mac[16], int wait)
{
    uint8_t b[6];
    uint8_t type;
    memcpy(b, mac, 6);
    if (send_cmd(t, RW_SVC_CMD_RESP0, b) != 0) {
        return -1;
    }
    memcpy(b, mac + 6, 6);
    if (send_cmd(t, RW_SVC_CMD_RESP1, b) != 0) {
        return -1;
    }
    memcpy(b, mac + 12, 4);
    b[4] = b[5] = 0xFF;
    if (send_cmd(t, RW_SVC_CMD_RESP2, b) != 0) {
        return -1;
    }
    if (!wait) {
        return 0;
    }
    if (!wait_rsp(t, 1u << RW_SVC_RSP_RESULT, &type, b, t->timeout_ms)) {
        fprintf(stderr, "service: no RESULT from the ECU\n");
        return -1;
    }
    print_result(b);
    return b[1];
}

/* CHAL_REQ; on a challenge fill chal and return 1, on a RESULT (refusal) print it and return 0, -1 timeout */
static int get_challenge(svc_tool_t *t, uint8_t op_table, uint8_t index, uint32_t value_pm, uint8_t chal[12])
{
    uint8_t b[6] = {op_table, index, (uint8_t)value_pm, (uint8_t)(value_pm >> 8), (uint8_t)(value_pm >> 16),
                    (uint8_t)(value_pm >> 24)};
    uint8_t type;
    int have = 0;
    if (send_cmd(t, RW_SVC_CMD_CHAL_REQ, b) != 0) {
        return -1;
    }
    while (have != 3) {
        if (!wait_rsp(t, (1u << RW_SVC_RSP_CHAL0) | (1u << RW_SVC_RSP_CHAL1) | (1u << RW_SVC_RSP_RESULT), &type, b,
                      t->timeout_ms)) {
            fprintf(stderr, "service: no challenge from the ECU\n");
            return -1;
        }
        if (type == RW_SVC_RSP_RESULT) {
            print_result(b);
            return 0;
        }
        memcpy(chal + (type == RW_SVC_RSP_CHAL0 ? 0 : 6), b, 6);
        have |= (type == RW_SVC_RSP_CHAL0) ? 1 : 2;
    }
    return 1;
}

static int do_op(svc_tool_t *t, uint8_t op_table, uint8_t index, uint32_t value_pm)
{
    uint8_t chal[12];
    uint8_t mac[16];
    int r;
    if (t->key_len == 0) {
        fprintf(stderr, "service: this operation needs --key-file\n");
        return 3;
    }
    r = get_challenge(t, op_table, index, value_pm, chal);
    if (r <= 0) {
        return r < 0 ? 3 : 1;
    }
    rw_svc_mac(t->key, (uint32_t)t->key_len, t->ecu, chal, op_table, index, value_pm, mac);
    r = send_mac(t, mac, 1);
    return r < 0 ? 3 : (r == RW_SVC_R_OK ? 0 : 1);
}

static int parse_frame(const char *s, rw_can_frame_t *f)
{
    unsigned id;
    int n = 0;
    const char *p = strchr(s, '#');
    memset(f, 0, sizeof *f);
    if (p == NULL || sscanf(s, "%x#", &id) != 1) {
        return -1;
    }
    for (++p; isxdigit((unsigned char)p[0]) && isxdigit((unsigned char)p[1]) && n < 8; p += 2) {
        unsigned v;
        (void)sscanf(p, "%2x", &v);
        f->data[n++] = (uint8_t)v;
    }
    f->id = id & 0x1FFFFFFFu;
    f->flags = RW_CAN_F_EXT;
    f->len = (uint8_t)n;
    return n == 8 ? 0 : -1;
}

static int do_replay(svc_tool_t *t, const char *path, int challenge)
{
    FILE *fp = fopen(path, "r");
    char line[128];
    rw_can_frame_t fr[4];
    int n = 0;
    uint8_t type;
    uint8_t b[6];
    int i;
    if (fp == NULL) {
        fprintf(stderr, "service: cannot open '%s'\n", path);
        return 3;
    }
    while (n < 4 && fgets(line, sizeof line, fp) != NULL) {
        if (parse_frame(line, &fr[n]) == 0) {
            n++;
        }
    }
    fclose(fp);
    if (n != 4) {
        fprintf(stderr, "service: '%s' does not hold a challenge request and three response frames\n", path);
        return 3;
    }
    if (challenge) { /* the same request again: a fresh challenge; then the old response */
        uint8_t chal[12];
        int r;
        if (rw_svc_parse(&fr[0], RW_PGN_SVC_CMD, &type, b) != RW_OK) {
            return 3;
        }
        r = get_challenge(t, b[0], b[1], (uint32_t)b[2] | ((uint32_t)b[3] << 8) | ((uint32_t)b[4] << 16) |
                                               ((uint32_t)b[5] << 24), chal);
        if (r <= 0) {
            return r < 0 ? 3 : 1;
        }
    }
    for (i = 1; i < 4; ++i) {
        if (send_frame(t, &fr[i]) != 0) {
            return 3;
        }
    }
    if (!wait_rsp(t, 1u << RW_SVC_RSP_RESULT, &type, b, t->timeout_ms)) {
        fprintf(stderr, "service: no RESULT from the ECU\n");
        return 3;
    }
    print_result(b);
    return b[1] == RW_SVC_R_OK ? 0 : 1;
}

static int do_guess(svc_tool_t *t, long n)
{
    uint8_t chal[12];
    uint8_t mac[16];
    unsigned counts[9] = {0};
    long i;
    long answered = 0;
    uint32_t x = (uint32_t)now_ms() | 1u;
    int r = get_challenge(t, RW_SVC_OP_CLEAR, 0, 0, chal);
    if (r < 0) {
        return 3;
    }
    for (i = 0; i < n; ++i) {
        int k;
        uint8_t type;
        uint8_t b[6];
        for (k = 0; k < 16; ++k) {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            mac[k] = (uint8_t)x;
        }
        if (send_mac(t, mac, 0) != 0) {
            return 3;
        }
        if (wait_rsp(t, 1u << RW_SVC_RSP_RESULT, &type, b, t->timeout_ms)) {
            answered++;
            if (b[1] < 9) {
                counts[b[1]]++;
            }
        }
    }
    printf("service guess sent %ld answered %ld", n, answered);
    for (i = 0; i < 9; ++i) {
        printf(" %s %u", g_codes[i], counts[i]);
    }
    printf("\n");
    return counts[RW_SVC_R_OK] == 0 ? 1 : 0;
}

static int do_read(svc_tool_t *t)
{
    uint8_t b[6] = {RW_SVC_READ_STATUS, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
    uint8_t type;
    unsigned got = 0;
    unsigned need;
    unsigned long long sum = 0;
    unsigned nonzero = 0;
    /* status and counters */
    if (send_cmd(t, RW_SVC_CMD_READ, b) != 0) {
        return 3;
    }
    need = 1 + RW_SVC_CNT_N;
    while (got < need && wait_rsp(t, (1u << RW_SVC_RSP_STATUS) | (1u << RW_SVC_RSP_COUNTER), &type, b, t->timeout_ms)) {
        got++;
        if (type == RW_SVC_RSP_STATUS) {
            printf("service status flags 0x%02x loaded %d nvm_fault %d key %d locked %d bad_slots %u record_seq %lu\n",
                   b[0], (b[0] & RW_SVC_F_LOADED) != 0, (b[0] & RW_SVC_F_NVM_FAULT) != 0, (b[0] & RW_SVC_F_KEY) != 0,
                   (b[0] & RW_SVC_F_LOCKED) != 0, b[1],
                   (unsigned long)((uint32_t)b[2] | ((uint32_t)b[3] << 8) | ((uint32_t)b[4] << 16) | ((uint32_t)b[5] << 24)));
        } else if (b[0] < RW_SVC_CNT_N) {
            printf("service counter %s %lu\n", g_cnt_names[b[0]],
                   (unsigned long)((uint32_t)b[2] | ((uint32_t)b[3] << 8) | ((uint32_t)b[4] << 16) | ((uint32_t)b[5] << 24)));
        }
    }
    if (got < need) {
        fprintf(stderr, "service: status incomplete (%u of %u frames)\n", got, need);
        return 3;
    }
    /* the table */
    b[0] = RW_SVC_READ_TABLE;
    if (send_cmd(t, RW_SVC_CMD_READ, b) != 0) {
        return 3;
    }
    got = 0;
    need = RW_WEAR_REC_BINS * RW_WEAR_REC_SECTORS + RW_WEAR_REC_RINGS;
    while (got < need && wait_rsp(t, 1u << RW_SVC_RSP_DATA, &type, b, t->timeout_ms)) {
        uint32_t v = (uint32_t)b[2] | ((uint32_t)b[3] << 8) | ((uint32_t)b[4] << 16) | ((uint32_t)b[5] << 24);
        got++;
        sum += v;
        if (v != 0) {
            nonzero++;
            printf("service %s %u %lu\n", b[0] == RW_SVC_TABLE_LINER ? "liner" : "ring", b[1], (unsigned long)v);
        }
    }
    printf("service table entries %u nonzero %u sum_pm %llu\n", got, nonzero, sum);
    if (got < need) {
        fprintf(stderr, "service: table incomplete\n");
        return 3;
    }
    /* the log, newest first */
    b[0] = RW_SVC_READ_LOG;
    if (send_cmd(t, RW_SVC_CMD_READ, b) != 0) {
        return 3;
    }
    for (;;) {
        uint8_t b2[6];
        if (!wait_rsp(t, 1u << RW_SVC_RSP_LOG, &type, b, t->timeout_ms)) {
            return 3;
        }
        if (b[0] == 0xFF) {
            printf("service log entries 0\n");
            break;
        }
        if (!wait_rsp(t, 1u << RW_SVC_RSP_LOG2, &type, b2, t->timeout_ms)) {
            return 3;
        }
        printf("service log age %u op %s table %u index %u seq %u cycles %lu entries %u\n", b[0],
               (b[1] & 15) == RW_SVC_OP_CLEAR ? "clear" : (b[1] & 15) == RW_SVC_OP_WRITE ? "write" : "rebase", b[1] >> 4,
               b[4], (unsigned)(b[2] | (b[3] << 8)),
               (unsigned long)((uint32_t)b2[2] | ((uint32_t)b2[3] << 8) | ((uint32_t)b2[4] << 16) | ((uint32_t)b2[5] << 24)),
               b[5]);
        if ((unsigned)b[0] + 1u >= b[5]) {
            break;
        }
    }
    return 0;
}

static int usage(void)
{
    fputs("usage: service --can IFACE [--key-file F] [--sa N] [--ecu N] [--timeout-ms N] VERB\n"
          "  read | clear | write liner|ring INDEX PM | rebase liner|ring INDEX PM  [--save FILE]\n"
          "  replay FILE [--challenge] | guess N\n"
          "Authenticated wear-table service of the ringwear ECU (docs/NVM.md).\n",
          stderr);
    return 2;
}

int rs_service_main(int argc, char **argv)
{
    static svc_tool_t t;
    const char *iface = NULL;
    const char *keyf = NULL;
    const char *savef = NULL;
    int i;
    int rc;
    int challenge = 0;
    char *verb[4] = {NULL, NULL, NULL, NULL};
    int nv = 0;
    memset(&t, 0, sizeof t);
    t.sa = 0xF9u; /* off-board diagnostic tool #1 */
    t.ecu = RW_SA_RINGWEAR;
    t.timeout_ms = 3000u;
    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--can") == 0 && i + 1 < argc) {
            iface = argv[++i];
        } else if (strcmp(argv[i], "--key-file") == 0 && i + 1 < argc) {
            keyf = argv[++i];
        } else if (strcmp(argv[i], "--save") == 0 && i + 1 < argc) {
            savef = argv[++i];
        } else if (strcmp(argv[i], "--sa") == 0 && i + 1 < argc) {
            t.sa = (uint8_t)strtoul(argv[++i], NULL, 0);
        } else if (strcmp(argv[i], "--ecu") == 0 && i + 1 < argc) {
            t.ecu = (uint8_t)strtoul(argv[++i], NULL, 0);
        } else if (strcmp(argv[i], "--timeout-ms") == 0 && i + 1 < argc) {
            t.timeout_ms = (uint32_t)strtoul(argv[++i], NULL, 10);
        } else if (strcmp(argv[i], "--challenge") == 0) {
            challenge = 1;
        } else if (strcmp(argv[i], "--help") == 0) {
            usage();
            return 0;
        } else if (argv[i][0] != '-' && nv < 4) {
            verb[nv++] = argv[i];
        } else {
            return usage();
        }
    }
    if (iface == NULL || nv == 0) {
        return usage();
    }
    if (keyf != NULL && rs_service_read_key(keyf, t.key, sizeof t.key, &t.key_len) != 0) {
        return 3;
    }
    if (rw_socketcan_open(&t.sc, iface, 0) != 0) {
        fprintf(stderr, "service: cannot open '%s'\n", iface);
        return 3;
    }
    rw_socketcan_hal(&t.sc, &t.can);
    if (savef != NULL && (t.save = fopen(savef, "w")) == NULL) {
        fprintf(stderr, "service: cannot write '%s'\n", savef);
        rw_socketcan_close(&t.sc);
        return 3;
    }
    if (strcmp(verb[0], "read") == 0 && nv == 1) {
        rc = do_read(&t);
    } else if (strcmp(verb[0], "clear") == 0 && nv == 1) {
        rc = do_op(&t, RW_SVC_OP_CLEAR, 0, 0);
    } else if ((strcmp(verb[0], "write") == 0 || strcmp(verb[0], "rebase") == 0) && nv == 4 &&
               (strcmp(verb[1], "liner") == 0 || strcmp(verb[1], "ring") == 0)) {
        uint8_t op = strcmp(verb[0], "write") == 0 ? RW_SVC_OP_WRITE : RW_SVC_OP_REBASE;
        uint8_t table = strcmp(verb[1], "ring") == 0 ? RW_SVC_TABLE_RING : RW_SVC_TABLE_LINER;
        rc = do_op(&t, (uint8_t)(op | (table << 4)), (uint8_t)strtoul(verb[2], NULL, 0),
                   (uint32_t)strtoul(verb[3], NULL, 0));
    } else if (strcmp(verb[0], "replay") == 0 && nv == 2) {
        rc = do_replay(&t, verb[1], challenge);
    } else if (strcmp(verb[0], "guess") == 0 && nv == 2) {
        rc = do_guess(&t, strtol(verb[1], NULL, 10));
    } else {
        rc = usage();
    }
    if (t.save != NULL) {
        fclose(t.save);
    }
    rw_socketcan_close(&t.sc);
    memset(t.key, 0, sizeof t.key);
    fflush(stdout);
    return rc;
}
