/*
 * Durability and exclusivity of the file-backed record store (hal/posix/nvm_file):
 * every program / erase ends with fdatasync() by default, so a commit the store reports
 * done (its trailer programmed) is on the disk, not only in the page cache; a file the
 * backend creates has its directory entry synced too; and the file is locked (flock,
 * exclusive, non-blocking) so a second ECU process on the same file is refused instead of
 * interleaving its commits with the first one's.
 * Run: build/tests/test_nvm_file_durable
 */
#define _DEFAULT_SOURCE 1
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nvm_file.h"
#include "rw_nvm.h"
#include "rw_test.h"

#define PAGE 16384u
#define PAGES 2u

static void out(const char *s) { fputs(s, stdout); }

static char g_path[256];
static uint8_t g_buf[2256];

/* a HAL that counts the program / erase calls it forwards to the file backend */
static rw_hal_nvm_t g_inner;
static uint32_t g_writes;
static int count_read(void *ctx, uint32_t addr, uint8_t *buf, uint32_t len)
{
    return g_inner.read(ctx, addr, buf, len);
}
static int count_program(void *ctx, uint32_t addr, const uint8_t *buf, uint32_t len)
{
    g_writes++;
    return g_inner.program(ctx, addr, buf, len);
}
static int count_erase(void *ctx, uint32_t page)
{
    g_writes++;
    return g_inner.erase(ctx, page);
}

static void test_nvm_file_created_and_synced(void)
{
    rw_nvm_file_t f;
    (void)unlink(g_path);
    RW_CHECK(rw_nvm_file_open(&f, g_path, PAGE, PAGES, 4u) == RW_OK);
    RW_CHECK(f.durable == 1);
    RW_CHECK(f.created == 1 && f.dir_syncs == 1u);
    RW_CHECK(f.syncs >= 1u); /* the erased image written at creation */
    rw_nvm_file_close(&f);
    RW_CHECK(rw_nvm_file_open(&f, g_path, PAGE, PAGES, 4u) == RW_OK);
    RW_CHECK(f.created == 0 && f.dir_syncs == 0u && f.syncs == 0u);
    rw_nvm_file_close(&f);
}

static void test_nvm_file_commit_is_synced(void)
{
    rw_nvm_file_t f;
    rw_nvm_t nvm;
    rw_hal_nvm_t h;
    uint32_t len = 0u;
    uint16_t fmt = 0u;
    uint32_t k;
    RW_CHECK(rw_nvm_file_open(&f, g_path, PAGE, PAGES, 4u) == RW_OK);
    rw_nvm_file_hal(&f, &g_inner);
    h = g_inner;
    h.read = count_read;
    h.program = count_program;
    h.erase = count_erase;
    RW_CHECK(rw_nvm_init(&nvm, &h, (uint32_t)sizeof g_buf) == RW_OK);
    (void)rw_nvm_mount(&nvm, g_buf, (uint32_t)sizeof g_buf, &len, &fmt);
    for (k = 0u; k < 9u; ++k) { /* 9 commits: 7 slots a page, so one page change with its erase */
        uint32_t i;
        const uint32_t syncs0 = f.syncs;
        g_writes = 0u;
        for (i = 0u; i < (uint32_t)sizeof g_buf; ++i) {
            g_buf[i] = (uint8_t)(k + i);
        }
        RW_CHECK(rw_nvm_commit(&nvm, g_buf, (uint32_t)sizeof g_buf, 1u) == RW_OK);
        /* one fdatasync per program / erase call, the trailer's included: when the commit
         * returns, the record is on the disk */
        RW_CHECK(g_writes > 0u && f.syncs - syncs0 == g_writes);
    }
    rw_test_note("syncs_per_commit", (double)g_writes);
    rw_nvm_file_close(&f);
}

static void test_nvm_file_locked(void)
{
    rw_nvm_file_t a;
    rw_nvm_file_t b;
    RW_CHECK(rw_nvm_file_open(&a, g_path, PAGE, PAGES, 4u) == RW_OK);
    /* a second user of the same file (another ECU process) is refused at once */
    RW_CHECK(rw_nvm_file_open(&b, g_path, PAGE, PAGES, 4u) == RW_E_IO);
    RW_CHECK(b.last_errno == EWOULDBLOCK && b.fd < 0);
    rw_nvm_file_close(&a);
    RW_CHECK(rw_nvm_file_open(&b, g_path, PAGE, PAGES, 4u) == RW_OK);
    rw_nvm_file_close(&b);
}

int main(void)
{
    const char *tmp = getenv("TMPDIR");
    snprintf(g_path, sizeof g_path, "%s/rw_nvm_durable_%ld.nvm", tmp != NULL ? tmp : "/tmp", (long)getpid());
    rw_test_begin(out, "nvm_file_durable");
    RW_RUN(test_nvm_file_created_and_synced);
    RW_RUN(test_nvm_file_commit_is_synced);
    RW_RUN(test_nvm_file_locked);
    (void)unlink(g_path);
    return rw_test_end();
}
