/* File-backed NVM backend (host only).  See nvm_file.h. */
#define _DEFAULT_SOURCE 1 /* flock() */
#include "nvm_file.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

static uint32_t image_bytes(const rw_nvm_file_t *f)
{
    return f->page_bytes * f->n_pages;
}

static uint32_t min_u32(uint32_t a, uint32_t b)
{
    return a < b ? a : b;
}

static int io_fail(rw_nvm_file_t *f)
{
    f->last_errno = errno;
    return RW_E_IO;
}

/* pread / pwrite all of len bytes (short transfers retried) */
static int rd_all(rw_nvm_file_t *f, uint32_t addr, uint8_t *buf, uint32_t len)
{
    uint32_t done = 0;
    while (done < len) {
        ssize_t r = pread(f->fd, buf + done, len - done, (off_t)addr + (off_t)done);
        if (r < 0 && errno == EINTR) {
            continue;
        }
        if (r < 0) {
            return io_fail(f);
        }
        if (r == 0) { /* shrunk behind our back: what is missing reads erased */
            memset(buf + done, 0xFF, len - done);
            return RW_OK;
        }
        done += (uint32_t)r;
    }
    return RW_OK;
}

static int wr_all(rw_nvm_file_t *f, uint32_t addr, const uint8_t *buf, uint32_t len)
{
    uint32_t done = 0;
    while (done < len) {
        ssize_t r = pwrite(f->fd, buf + done, len - done, (off_t)addr + (off_t)done);
        if (r < 0 && errno == EINTR) {
            continue;
        }
        if (r <= 0) {
            return io_fail(f);
        }
        done += (uint32_t)r;
    }
    return RW_OK;
}

/* the end of a program / erase: the data is on the disk before the call returns */
static int sync_data(rw_nvm_file_t *f)
{
    if (!f->durable) {
        return RW_OK;
    }
    if (fdatasync(f->fd) != 0) {
        return io_fail(f);
    }
    f->syncs++;
    return RW_OK;
}

/* the directory entry of a file just created (rename / create are durable only then) */
static int sync_dir(rw_nvm_file_t *f, const char *path)
{
    char dir[512];
    const char *slash = strrchr(path, '/');
    size_t n = slash == NULL ? 1u : (size_t)(slash - path);
    int fd;
    if (slash == NULL) {
        dir[0] = '.';
    } else if (n == 0u) {
        dir[0] = '/';
        n = 1u;
    } else if (n < sizeof dir) {
        memcpy(dir, path, n);
    } else {
        errno = ENAMETOOLONG;
        return io_fail(f);
    }
    dir[n] = '\0';
    fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        return io_fail(f);
    }
    if (fsync(fd) != 0) {
        (void)close(fd);
        return io_fail(f);
    }
    (void)close(fd);
    f->dir_syncs++;
    return RW_OK;
}

static int file_read(void *ctx, uint32_t addr, uint8_t *buf, uint32_t len)
{
    rw_nvm_file_t *f = (rw_nvm_file_t *)ctx;
    if (f == NULL || buf == NULL || f->fd < 0 || addr > image_bytes(f) || len > image_bytes(f) - addr) {
        return RW_E_ARG;
    }
    return rd_all(f, addr, buf, len);
}

static int file_program(void *ctx, uint32_t addr, const uint8_t *buf, uint32_t len)
{
    rw_nvm_file_t *f = (rw_nvm_file_t *)ctx;
    uint8_t tmp[256];
    uint32_t off;
    if (f == NULL || buf == NULL || f->fd < 0 || addr > image_bytes(f) || len > image_bytes(f) - addr ||
        addr % f->write_bytes != 0 || len % f->write_bytes != 0) {
        return RW_E_ARG;
    }
    for (off = 0; off < len; off += (uint32_t)sizeof tmp) {
        uint32_t n = min_u32(len - off, (uint32_t)sizeof tmp);
        uint32_t i;
        int r = rd_all(f, addr + off, tmp, n);
        if (r != RW_OK) {
            return r;
        }
        for (i = 0; i < n; ++i) {
            tmp[i] &= buf[off + i]; /* flash: bits can only be cleared */
        }
        r = wr_all(f, addr + off, tmp, n);
        if (r != RW_OK) {
            return r;
        }
    }
    return sync_data(f);
}

static int file_erase(void *ctx, uint32_t page)
{
    rw_nvm_file_t *f = (rw_nvm_file_t *)ctx;
    uint8_t ff[256];
    uint32_t off;
    if (f == NULL || f->fd < 0 || page >= f->n_pages) {
        return RW_E_ARG;
    }
    memset(ff, 0xFF, sizeof ff);
    for (off = 0; off < f->page_bytes; off += (uint32_t)sizeof ff) {
        uint32_t n = min_u32(f->page_bytes - off, (uint32_t)sizeof ff);
        int r = wr_all(f, page * f->page_bytes + off, ff, n);
        if (r != RW_OK) {
            return r;
        }
    }
    return sync_data(f);
}

rw_status_t rw_nvm_file_open(rw_nvm_file_t *f, const char *path, uint32_t page_bytes, uint32_t n_pages,
                             uint32_t write_bytes)
{
    struct stat st;
    uint8_t ff[256];
    uint32_t size;
    uint32_t have;
    if (f == NULL) {
        return RW_E_ARG;
    }
    memset(f, 0, sizeof *f);
    f->fd = -1;
    if (path == NULL || page_bytes == 0 || n_pages == 0 || page_bytes > 0x7FFFFFFFu / n_pages ||
        (write_bytes != 1 && write_bytes != 2 && write_bytes != 4 && write_bytes != 8) ||
        page_bytes % write_bytes != 0) {
        return RW_E_ARG;
    }
    f->page_bytes = page_bytes;
    f->n_pages = n_pages;
    f->write_bytes = write_bytes;
    f->durable = 1;
    f->fd = open(path, O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (f->fd >= 0) {
        f->created = 1;
    } else if (errno == EEXIST) {
        f->fd = open(path, O_RDWR | O_CLOEXEC);
    }
    if (f->fd < 0) {
        f->last_errno = errno;
        return RW_E_IO;
    }
    errno = 0;
    if (fstat(f->fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        f->last_errno = errno != 0 ? errno : EINVAL;
        close(f->fd);
        f->fd = -1;
        return RW_E_IO;
    }
    /* one user at a time: a second ECU process on the same record would interleave commits */
    if (flock(f->fd, LOCK_EX | LOCK_NB) != 0) {
        f->last_errno = errno;
        close(f->fd);
        f->fd = -1;
        return RW_E_IO;
    }
    size = image_bytes(f);
    have = st.st_size < (off_t)size ? (uint32_t)st.st_size : size;
    memset(ff, 0xFF, sizeof ff);
    while (have < size) { /* a new or truncated image: the missing tail is erased flash */
        uint32_t n = min_u32(size - have, (uint32_t)sizeof ff);
        if (wr_all(f, have, ff, n) != RW_OK) {
            close(f->fd);
            f->fd = -1;
            return RW_E_IO;
        }
        have += n;
        f->extended_bytes += n;
    }
    if ((f->extended_bytes > 0u && sync_data(f) != RW_OK) || (f->created && sync_dir(f, path) != RW_OK)) {
        close(f->fd);
        f->fd = -1;
        return RW_E_IO;
    }
    return RW_OK;
}

void rw_nvm_file_hal(rw_nvm_file_t *f, rw_hal_nvm_t *nvm)
{
    if (f == NULL || nvm == NULL) {
        return;
    }
    nvm->ctx = f;
    nvm->read = file_read;
    nvm->program = file_program;
    nvm->erase = file_erase;
    nvm->page_bytes = f->page_bytes;
    nvm->n_pages = f->n_pages;
    nvm->write_bytes = f->write_bytes;
}

void rw_nvm_file_close(rw_nvm_file_t *f)
{
    if (f != NULL && f->fd >= 0) {
        close(f->fd);
        f->fd = -1;
    }
}
