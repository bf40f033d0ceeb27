/* Record store (firmware/store/rw_nvm) over the RAM flash backend (hal/sim/nvm_ram):
 * CRC-32, flash semantics, commits rotating over the pages, an exhaustive
 * power cut at every program / erase operation of a commit (clean and torn),
 * and corrupted images.  Freestanding (host and target). */
#include "nvm_ram.h"
#include "rw_model_tests.h"
#include "rw_nvm.h"
#include "rw_wear_rec.h"

#define SMALL_PAGE 256u
#define SMALL_PAGES 3u
#define SMALL_PAYLOAD 60u /* slot 16 + 64 + 8 = 88 bytes: 2 slots per page */
#define BIG_PAGE 8192u    /* the wear record: slot 2280 bytes, 3 per page */
#define BIG_PAGES 2u

static uint8_t g_img[BIG_PAGE * BIG_PAGES];
static uint8_t g_snap[BIG_PAGE * BIG_PAGES];
static uint8_t g_buf[RW_WEAR_REC_V2_BYTES]; /* the largest payload these tests use */
static uint8_t g_want[RW_WEAR_REC_V2_BYTES];
static rw_nvm_ram_t g_ram;
static rw_hal_nvm_t g_hal;
static rw_nvm_t g_nvm;

static void copy_bytes(uint8_t *d, const uint8_t *s, uint32_t n)
{
    uint32_t i;
    for (i = 0u; i < n; ++i) {
        d[i] = s[i];
    }
}

static int same_bytes(const uint8_t *a, const uint8_t *b, uint32_t n)
{
    uint32_t i;
    for (i = 0u; i < n; ++i) {
        if (a[i] != b[i]) {
            return 0;
        }
    }
    return 1;
}

/* the payload of commit number c (c = 0: none) */
static void pattern(uint8_t *p, uint32_t n, uint32_t c)
{
    uint32_t i;
    uint32_t x = 0x12345678u ^ (c * 0x9E3779B9u);
    for (i = 0u; i < n; ++i) {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        p[i] = (uint8_t)(x >> 11);
    }
}

static void dev_setup(uint32_t page, uint32_t pages, uint32_t wb)
{
    RW_CHECK(rw_nvm_ram_init(&g_ram, g_img, page, pages, wb) == RW_OK);
    rw_nvm_ram_fill(&g_ram, 0xFFu);
    rw_nvm_ram_hal(&g_ram, &g_hal);
}

/* power-up: init + mount a fresh store on the image */
static rw_status_t boot(uint32_t payload, uint32_t *len, uint16_t *fmt)
{
    rw_status_t st = rw_nvm_init(&g_nvm, &g_hal, payload);
    if (st != RW_OK) {
        return st;
    }
    return rw_nvm_mount(&g_nvm, g_buf, sizeof g_buf, len, fmt);
}

static void test_crc32_vectors(void)
{
    static const uint8_t check[9] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    uint8_t zeros[32];
    uint32_t i;
    uint32_t reg;
    for (i = 0u; i < 32u; ++i) {
        zeros[i] = 0u;
    }
    RW_CHECK(rw_crc32(check, 9u) == 0xCBF43926u); /* the catalogue check value of CRC-32/ISO-HDLC */
    RW_CHECK(rw_crc32(check, 0u) == 0u);
    RW_CHECK(rw_crc32(zeros, 32u) == 0x190A55ADu); /* 32 zero bytes (RFC 3720 B.4 uses CRC-32C; this is IEEE) */
    reg = rw_crc32_update(0xFFFFFFFFu, check, 4u);
    reg = rw_crc32_update(reg, check + 4, 5u);
    RW_CHECK((reg ^ 0xFFFFFFFFu) == 0xCBF43926u);
}

static void test_nvm_ram_flash_semantics(void)
{
    uint8_t a[8] = {0xF0u, 0x0Fu, 0xFFu, 0x00u, 0x55u, 0xAAu, 0xFFu, 0xFFu};
    uint8_t b[8] = {0x0Fu, 0x0Fu, 0x00u, 0xFFu, 0xFFu, 0xFFu, 0xFFu, 0xFFu};
    uint8_t r[8];
    dev_setup(SMALL_PAGE, 2u, 4u);
    RW_CHECK(g_hal.program(g_hal.ctx, 8u, a, 8u) == RW_OK);
    RW_CHECK(g_hal.program(g_hal.ctx, 8u, b, 8u) == RW_OK); /* only clears bits */
    RW_CHECK(g_hal.read(g_hal.ctx, 8u, r, 8u) == RW_OK);
    RW_CHECK(r[0] == 0x00u && r[1] == 0x0Fu && r[2] == 0x00u && r[3] == 0x00u && r[4] == 0x55u && r[5] == 0xAAu);
    RW_CHECK(g_hal.program(g_hal.ctx, 2u, a, 4u) == RW_E_ARG);  /* misaligned */
    RW_CHECK(g_hal.program(g_hal.ctx, 4u, a, 3u) == RW_E_ARG);  /* not whole units */
    RW_CHECK(g_hal.program(g_hal.ctx, 2u * SMALL_PAGE - 4u, a, 8u) == RW_E_ARG); /* past the end */
    RW_CHECK(g_hal.erase(g_hal.ctx, 2u) == RW_E_ARG);
    RW_CHECK(g_hal.erase(g_hal.ctx, 0u) == RW_OK);
    RW_CHECK(g_hal.read(g_hal.ctx, 8u, r, 8u) == RW_OK && r[0] == 0xFFu && r[3] == 0xFFu);
    /* a cut: the 3rd operation (the 3rd unit of this call) fails, the first two are done */
    rw_nvm_ram_arm(&g_ram, 3u, 0u, 1u);
    RW_CHECK(g_hal.program(g_hal.ctx, 0u, b, 8u) == RW_OK); /* ops 1, 2 */
    RW_CHECK(g_hal.program(g_hal.ctx, 16u, b, 8u) == RW_E_IO);
    RW_CHECK(g_ram.ops == 3u && !g_ram.powered);
    RW_CHECK(g_hal.read(g_hal.ctx, 16u, r, 4u) == RW_E_IO && g_hal.erase(g_hal.ctx, 1u) == RW_E_IO);
    rw_nvm_ram_power_on(&g_ram);
    RW_CHECK(g_hal.read(g_hal.ctx, 16u, r, 8u) == RW_OK && r[0] == 0xFFu && r[4] == 0xFFu); /* not done */
    RW_CHECK(g_hal.read(g_hal.ctx, 0u, r, 8u) == RW_OK && r[0] == 0x0Fu && r[2] == 0x00u);
    /* a torn program clears only some of the bits */
    rw_nvm_ram_arm(&g_ram, 1u, 1u, 7u);
    a[0] = a[1] = a[2] = a[3] = 0x00u;
    RW_CHECK(g_hal.program(g_hal.ctx, 32u, a, 4u) == RW_E_IO);
    rw_nvm_ram_power_on(&g_ram);
    RW_CHECK(g_hal.read(g_hal.ctx, 32u, r, 4u) == RW_OK);
    RW_CHECK(!(r[0] == 0u && r[1] == 0u && r[2] == 0u && r[3] == 0u) &&
             !(r[0] == 0xFFu && r[1] == 0xFFu && r[2] == 0xFFu && r[3] == 0xFFu));
}

static void test_nvm_init_checks(void)
{
    rw_hal_nvm_t h;
    dev_setup(SMALL_PAGE, SMALL_PAGES, 4u);
    h = g_hal;
    RW_CHECK(rw_nvm_init(&g_nvm, &h, SMALL_PAYLOAD) == RW_OK);
    RW_CHECK(g_nvm.slot_bytes == 88u && g_nvm.slots_per_page == 2u);
    RW_CHECK(rw_nvm_init(&g_nvm, &h, SMALL_PAGE) == RW_E_CONFIG); /* no slot fits a page */
    RW_CHECK(rw_nvm_init(&g_nvm, &h, 0u) == RW_E_CONFIG);
    h.n_pages = 1u;
    RW_CHECK(rw_nvm_init(&g_nvm, &h, SMALL_PAYLOAD) == RW_E_CONFIG); /* two pages at least */
    h = g_hal;
    h.write_bytes = 16u;
    RW_CHECK(rw_nvm_init(&g_nvm, &h, SMALL_PAYLOAD) == RW_E_CONFIG);
    h = g_hal;
    h.erase = NULL;
    RW_CHECK(rw_nvm_init(&g_nvm, &h, SMALL_PAYLOAD) == RW_E_ARG);
    RW_CHECK(rw_nvm_init(NULL, &g_hal, SMALL_PAYLOAD) == RW_E_ARG);
    /* commit before mount is refused */
    RW_CHECK(rw_nvm_init(&g_nvm, &g_hal, SMALL_PAYLOAD) == RW_OK);
    RW_CHECK(rw_nvm_commit(&g_nvm, g_buf, 4u, 1u) == RW_E_ARG);
}

/* commits rotate over the pages; every boot loads the newest; a page is erased once per rotation */
static void test_nvm_commit_rotation(void)
{
    uint32_t len = 1u;
    uint16_t fmt = 9u;
    uint32_t c;
    uint8_t p[SMALL_PAYLOAD];
    dev_setup(SMALL_PAGE, SMALL_PAGES, 4u);
    RW_CHECK(boot(SMALL_PAYLOAD, &len, &fmt) == RW_OK && len == 0u && g_nvm.fault == 0u); /* blank */
    for (c = 1u; c <= 20u; ++c) {
        uint32_t n = SMALL_PAYLOAD - (c % 7u); /* lengths vary */
        pattern(p, n, c);
        RW_CHECK(rw_nvm_commit(&g_nvm, p, n, (uint16_t)c) == RW_OK);
        RW_CHECK(boot(SMALL_PAYLOAD, &len, &fmt) == RW_OK);
        RW_CHECK(len == n && fmt == (uint16_t)c && g_nvm.seq == c && same_bytes(g_buf, p, n));
        RW_CHECK(g_nvm.diag.corrupt == 0u && g_nvm.diag.torn == 0u);
        RW_CHECK(g_nvm.diag.valid == (c < 6u ? c : 6u) - (c > 6u && (c % 2u) == 1u ? 1u : 0u));
    }
    /* 20 commits, 2 slots per page: pages entered 10 times */
    RW_CHECK(g_ram.n_erase == 10u);
    RW_CHECK(rw_nvm_commit(&g_nvm, p, SMALL_PAYLOAD + 1u, 1u) == RW_E_ARG);
}

typedef struct {
    uint32_t cuts;      /* power cuts enumerated */
    uint32_t old_wins;  /* the boot found the previous commit */
    uint32_t new_wins;  /* ... the new one */
    uint32_t bad;       /* anything else: a mix, corrupt, older */
    uint32_t recover_bad; /* the commit after the reboot did not become the newest */
} cut_stats_t;

/* For commit number c of `payload`-byte records (after c - 1 good ones), cut power at every operation
 * k = 1 .. ops(c), clean and torn, reboot and check: the store holds commit c - 1 or c exactly, then
 * one more commit works and wins. */
static void sweep_commit(uint32_t c, uint32_t payload, cut_stats_t *st)
{
    static rw_nvm_t before;
    uint32_t img = g_ram.page_bytes * g_ram.n_pages;
    uint32_t len = 0u;
    uint16_t fmt = 0u;
    uint32_t k;
    uint32_t ops;
    uint32_t tear;
    uint32_t i;
    rw_nvm_ram_fill(&g_ram, 0xFFu);
    RW_CHECK(boot(payload, &len, &fmt) == RW_OK);
    for (i = 1u; i < c; ++i) {
        pattern(g_want, payload, i);
        RW_CHECK(rw_nvm_commit(&g_nvm, g_want, payload, (uint16_t)i) == RW_OK);
    }
    copy_bytes(g_snap, g_img, img);
    copy_bytes((uint8_t *)&before, (const uint8_t *)&g_nvm, (uint32_t)sizeof before);
    /* count the operations of commit c */
    pattern(g_want, payload, c);
    rw_nvm_ram_arm(&g_ram, 0u, 0u, 1u);
    RW_CHECK(rw_nvm_commit(&g_nvm, g_want, payload, (uint16_t)c) == RW_OK);
    ops = g_ram.ops;
    /* the program units of one slot, plus the erase when the commit enters a page */
    RW_CHECK(ops == rw_nvm_commit_units(&g_nvm, payload) + ((c - 1u) % g_nvm.slots_per_page == 0u ? 1u : 0u));
    for (k = 1u; k <= ops; ++k) {
        for (tear = 0u; tear < 2u; ++tear) {
            rw_status_t bs;
            int is_old;
            int is_new;
            copy_bytes(g_img, g_snap, img);
            copy_bytes((uint8_t *)&g_nvm, (const uint8_t *)&before, (uint32_t)sizeof before);
            rw_nvm_ram_arm(&g_ram, k, (uint8_t)tear, 0x2545F491u + k * 977u + tear);
            pattern(g_want, payload, c);
            if (rw_nvm_commit(&g_nvm, g_want, payload, (uint16_t)c) != RW_E_IO) {
                st->bad++;
            }
            rw_nvm_ram_power_on(&g_ram);
            st->cuts++;
            bs = boot(payload, &len, &fmt);
            is_new = (bs == RW_OK && len == payload && fmt == (uint16_t)c && g_nvm.seq == c &&
                      same_bytes(g_buf, g_want, payload));
            pattern(g_want, payload, c - 1u);
            if (c == 1u) { /* nothing before: an empty store (blank, or torn slots and a fault) */
                is_old = (len == 0u && g_nvm.seq == 0u && (bs == RW_OK || bs == RW_E_CORRUPT));
            } else {
                is_old = (bs == RW_OK && len == payload && fmt == (uint16_t)(c - 1u) && g_nvm.seq == c - 1u &&
                          same_bytes(g_buf, g_want, payload));
            }
            if (is_new) {
                st->new_wins++;
            } else if (is_old) {
                st->old_wins++;
            } else {
                st->bad++;
            }
            /* the store goes on: the next commit is the newest after another reboot */
            pattern(g_want, payload, c + 100u);
            if (rw_nvm_commit(&g_nvm, g_want, payload, 77u) != RW_OK || boot(payload, &len, &fmt) != RW_OK ||
                len != payload || fmt != 77u || !same_bytes(g_buf, g_want, payload)) {
                st->recover_bad++;
            }
        }
    }
}

static void note_stats(const char *what, const cut_stats_t *st)
{
    rw_test_puts("  note ");
    rw_test_puts(what);
    rw_test_puts("\n");
    rw_test_note("power_cuts", (double)st->cuts);
    rw_test_note("boots_previous_commit", (double)st->old_wins);
    rw_test_note("boots_new_commit", (double)st->new_wins);
}

/* every commit of three rotations over 3 small pages, for program units of 1, 4 and 8 bytes */
static void test_nvm_powercut_every_op_small(void)
{
    static const uint32_t wbs[3] = {1u, 4u, 8u};
    cut_stats_t st = {0u, 0u, 0u, 0u, 0u};
    uint32_t w;
    uint32_t c;
    for (w = 0u; w < 3u; ++w) {
        dev_setup(SMALL_PAGE, SMALL_PAGES, wbs[w]);
        for (c = 1u; c <= 3u * SMALL_PAGES * 2u + 1u; ++c) {
            sweep_commit(c, SMALL_PAYLOAD, &st);
        }
    }
    note_stats("small pages (256 B x 3, units 1/4/8 B, commits 1..19)", &st);
    RW_CHECK(st.cuts == 2u * (19u * (88u + 22u + 11u) + 3u * 10u)); /* both tear modes, 10 of 19 commits erase */
    RW_CHECK(st.bad == 0u && st.recover_bad == 0u);
    RW_CHECK(st.old_wins > 0u && st.new_wins > 0u);
}

/* the target's slot geometry (RW_SVC_NVM_PAYLOAD there: a format-2 record's 2256 bytes, which its
 * one-cylinder record fits) on 2 x 8 KiB pages, 4-byte units: the first commit, an append, the last
 * slot of a page and the page change with its erase */
static void test_nvm_powercut_every_op_wear_record(void)
{
    cut_stats_t st = {0u, 0u, 0u, 0u, 0u};
    uint32_t c;
    dev_setup(BIG_PAGE, BIG_PAGES, 4u);
    for (c = 1u; c <= 4u; ++c) {
        if (c == 2u) {
            continue; /* same shape as 3 */
        }
        sweep_commit(c, RW_WEAR_REC_V2_BYTES, &st);
    }
    note_stats("wear record (2256 B) on 8 KiB x 2, 4-byte units, commits 1, 3, 4", &st);
    rw_test_note("ops_per_commit_wear_record", (double)rw_nvm_commit_units(&g_nvm, RW_WEAR_REC_V2_BYTES));
    RW_CHECK(st.cuts >= 2u * 3u * 570u);
    RW_CHECK(st.bad == 0u && st.recover_bad == 0u && st.old_wins > 0u && st.new_wins > 0u);
}

/* --------------------------------------------------------------- corruption */

static uint32_t slot_addr(uint32_t page, uint32_t slot)
{
    return page * SMALL_PAGE + slot * 88u;
}

/* 5 commits on 3 pages x 2 slots: seq 1,2 in page 0, 3,4 in page 1, 5 in page 2 slot 0 */
static void five_commits(void)
{
    uint32_t len;
    uint16_t fmt;
    uint32_t c;
    dev_setup(SMALL_PAGE, SMALL_PAGES, 4u);
    RW_CHECK(boot(SMALL_PAYLOAD, &len, &fmt) == RW_OK);
    for (c = 1u; c <= 5u; ++c) {
        pattern(g_want, SMALL_PAYLOAD, c);
        RW_CHECK(rw_nvm_commit(&g_nvm, g_want, SMALL_PAYLOAD, (uint16_t)c) == RW_OK);
    }
}

static int boots_to(uint32_t want_seq, uint32_t corrupt, uint32_t torn)
{
    uint32_t len = 0u;
    uint16_t fmt = 0u;
    rw_status_t st = boot(SMALL_PAYLOAD, &len, &fmt);
    pattern(g_want, SMALL_PAYLOAD, want_seq);
    return st == RW_OK && g_nvm.seq == want_seq && len == SMALL_PAYLOAD && fmt == (uint16_t)want_seq &&
           same_bytes(g_buf, g_want, SMALL_PAYLOAD) && g_nvm.diag.corrupt == corrupt && g_nvm.diag.torn == torn &&
           g_nvm.fault == 0u;
}

static void test_nvm_corrupt_records(void)
{
    uint32_t newest = slot_addr(2u, 0u);
    uint32_t len;
    uint16_t fmt;
    uint32_t i;
    five_commits();
    RW_CHECK(boots_to(5u, 0u, 0u));
    g_img[newest + 1u] ^= 0x10u; /* magic */
    RW_CHECK(boots_to(4u, 1u, 0u));
    five_commits();
    g_img[newest + 5u] ^= 0x01u; /* sequence number (the trailer no longer matches) */
    RW_CHECK(boots_to(4u, 0u, 1u));
    five_commits();
    g_img[newest + 8u] = 0xFFu; /* length > max */
    RW_CHECK(boots_to(4u, 1u, 0u));
    five_commits();
    g_img[newest + 16u + 33u] ^= 0x80u; /* one payload bit */
    RW_CHECK(boots_to(4u, 1u, 0u));
    five_commits();
    g_img[newest + 12u] ^= 0x04u; /* the CRC itself */
    RW_CHECK(boots_to(4u, 1u, 0u));
    five_commits();
    g_img[newest + 88u - 8u] ^= 0x20u; /* the commit trailer: an unfinished record */
    RW_CHECK(boots_to(4u, 0u, 1u));
    five_commits();
    g_img[slot_addr(1u, 0u) + 20u] ^= 0x02u; /* an older record: the newest still wins, counted */
    RW_CHECK(boots_to(5u, 1u, 0u));
    /* the newest page erased: the newest of the others */
    five_commits();
    RW_CHECK(g_hal.erase(g_hal.ctx, 2u) == RW_OK);
    RW_CHECK(boots_to(4u, 0u, 0u));
    /* after a corrupt newest record the next commit is seq 5 again and wins; the store goes on */
    five_commits();
    g_img[newest + 40u] ^= 0x08u;
    RW_CHECK(boots_to(4u, 1u, 0u));
    pattern(g_want, SMALL_PAYLOAD, 5u);
    RW_CHECK(rw_nvm_commit(&g_nvm, g_want, SMALL_PAYLOAD, 5u) == RW_OK);
    RW_CHECK(boot(SMALL_PAYLOAD, &len, &fmt) == RW_OK && g_nvm.seq == 5u && same_bytes(g_buf, g_want, SMALL_PAYLOAD));
    /* nothing valid: garbage, all zeros, every record damaged -> empty, fault, no crash */
    for (i = 0u; i < 3u; ++i) {
        five_commits();
        if (i == 0u) {
            pattern(g_img, SMALL_PAGE * SMALL_PAGES, 99u);
        } else if (i == 1u) {
            rw_nvm_ram_fill(&g_ram, 0x00u);
        } else {
            uint32_t p;
            uint32_t s;
            for (p = 0u; p < SMALL_PAGES; ++p) {
                for (s = 0u; s < 2u; ++s) {
                    g_img[slot_addr(p, s) + 17u] ^= 0x40u;
                }
            }
        }
        len = 5u;
        RW_CHECK(boot(SMALL_PAYLOAD, &len, &fmt) == RW_E_CORRUPT && len == 0u && g_nvm.fault == 1u && g_nvm.seq == 0u);
        RW_CHECK(g_nvm.diag.corrupt + g_nvm.diag.torn > 0u);
        /* a fresh table is committed and found */
        pattern(g_want, SMALL_PAYLOAD, 1u);
        RW_CHECK(rw_nvm_commit(&g_nvm, g_want, SMALL_PAYLOAD, 1u) == RW_OK);
        RW_CHECK(boot(SMALL_PAYLOAD, &len, &fmt) == RW_OK && len == SMALL_PAYLOAD && g_nvm.fault == 0u);
    }
}

/* HAL failures during a commit and at mount are errors, never a lost previous record */
static void test_nvm_io_errors(void)
{
    uint32_t len;
    uint16_t fmt;
    five_commits();
    rw_nvm_ram_arm(&g_ram, 1u, 0u, 1u);
    pattern(g_want, SMALL_PAYLOAD, 6u);
    RW_CHECK(rw_nvm_commit(&g_nvm, g_want, SMALL_PAYLOAD, 6u) == RW_E_IO);
    RW_CHECK(g_nvm.diag.commit_errors == 1u && g_nvm.diag.io_errors >= 1u);
    RW_CHECK(boot(SMALL_PAYLOAD, &len, &fmt) == RW_E_IO); /* still without power: reads fail */
    rw_nvm_ram_power_on(&g_ram);
    RW_CHECK(boots_to(5u, 0u, 0u)); /* the first unit of commit 6 was cut cleanly: its slot is still blank */
}

void rw_tests_nvm(void)
{
    RW_RUN(test_crc32_vectors);
    RW_RUN(test_nvm_ram_flash_semantics);
    RW_RUN(test_nvm_init_checks);
    RW_RUN(test_nvm_commit_rotation);
    RW_RUN(test_nvm_powercut_every_op_small);
    RW_RUN(test_nvm_powercut_every_op_wear_record);
    RW_RUN(test_nvm_corrupt_records);
    RW_RUN(test_nvm_io_errors);
}
