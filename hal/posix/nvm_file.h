/**
 * @file nvm_file.h
 * @brief NVM backend on a host file with flash semantics (host only: POSIX
 *        file I/O).  build/ringwear-ecu --nvm FILE uses it.
 *
 * The file holds the n_pages * page_bytes image.  Opening creates a missing
 * file erased (0xFF) and extends a short (truncated) one with 0xFF, so a
 * truncated tail reads as erased and the record store sees torn or missing
 * records, never a crash; a longer file is used up to the image size.
 * program() ANDs into the file (read, AND, write), erase() writes 0xFF; each
 * call ends with fdatasync() (`durable`, set by the open), so a record the
 * store reported committed (its trailer programmed) survives an OS crash or a
 * power cut of the host too; a file the open creates (mode 0600) has its
 * directory fsync()ed as well.  The open takes an exclusive advisory lock
 * (flock, non-blocking) for the life of the descriptor: a second process (or
 * a second open) on the same file gets RW_E_IO with last_errno EWOULDBLOCK
 * instead of interleaving its commits.  Errors: RW_E_IO (errno in
 * last_errno).  Not reentrant on one context; calls block on the file.
 */
#ifndef RW_NVM_FILE_H
#define RW_NVM_FILE_H

#include "rw_hal_nvm.h"

typedef struct {
    int fd;
    int last_errno;
    uint32_t page_bytes, n_pages, write_bytes;
    uint32_t extended_bytes; /**< bytes of 0xFF appended at open (0 unless the file was short / new) */
    int durable;             /**< 1 (the default): fdatasync at the end of every program / erase */
    int created;             /**< 1: the file did not exist and was created by this open */
    uint32_t syncs;          /**< fdatasync calls made on the file since the open */
    uint32_t dir_syncs;      /**< fsync calls made on the file's directory (1 after creating it) */
} rw_nvm_file_t;

/** Open (create) path as an image of n_pages x page_bytes, program unit write_bytes.
 *  @return RW_OK, RW_E_ARG (bad geometry), RW_E_IO (open / extend failed; errno in f->last_errno). */
rw_status_t rw_nvm_file_open(rw_nvm_file_t *f, const char *path, uint32_t page_bytes, uint32_t n_pages,
                             uint32_t write_bytes);
void rw_nvm_file_hal(rw_nvm_file_t *f, rw_hal_nvm_t *nvm);
void rw_nvm_file_close(rw_nvm_file_t *f);

#endif /* RW_NVM_FILE_H */
