/* Power-cut-safe record store.  See rw_nvm.h and docs/NVM.md. */
#include "rw_nvm.h"
#include "rw_le.h"

#define CHUNK 64u /* bytes per read / program on the stack */

/* CRC-32/IEEE, reflected, 4 bits per step: t[i] = crc of nibble i (Sarwate, nibble-wise) */
static const uint32_t rw_crc32_tab[16] = {0x00000000u, 0x1DB71064u, 0x3B6E20C8u, 0x26D930ACu,
                                          0x76DC4190u, 0x6B6B51F4u, 0x4DB26158u, 0x5005713Cu,
                                          0xEDB88320u, 0xF00F9344u, 0xD6D6A3E8u, 0xCB61B38Cu,
                                          0x9B64C2B0u, 0x86D3D2D4u, 0xA00AE278u, 0xBDBDF21Cu};

uint32_t rw_crc32_update(uint32_t reg, const uint8_t *data, uint32_t len)
{
    uint32_t i;
    if (data == NULL) {
        return reg;
    }
    for (i = 0u; i < len; ++i) {
        reg ^= data[i];
        reg = (reg >> 4) ^ rw_crc32_tab[reg & 0xFu];
        reg = (reg >> 4) ^ rw_crc32_tab[reg & 0xFu];
    }
    return reg;
}

uint32_t rw_crc32(const uint8_t *data, uint32_t len)
{
    return rw_crc32_update(0xFFFFFFFFu, data, len) ^ 0xFFFFFFFFu;
}

static uint32_t align8(uint32_t n)
{
    return (n + 7u) & ~7u;
}

static uint32_t min_u32(uint32_t a, uint32_t b)
{
    return a < b ? a : b;
}

rw_status_t rw_nvm_init(rw_nvm_t *nvm, const rw_hal_nvm_t *hal, uint32_t max_payload)
{
    uint32_t i;
    uint8_t *b = (uint8_t *)nvm;
    uint32_t wb;
    if (nvm == NULL) {
        return RW_E_ARG;
    }
    for (i = 0u; i < sizeof *nvm; ++i) {
        b[i] = 0u;
    }
    nvm->newest_page = RW_NVM_NONE;
    if (hal == NULL || hal->read == NULL || hal->program == NULL || hal->erase == NULL) {
        return RW_E_ARG;
    }
    wb = hal->write_bytes;
    if (hal->n_pages < 2u || hal->n_pages > RW_NVM_MAX_PAGES || (wb != 1u && wb != 2u && wb != 4u && wb != 8u) ||
        hal->page_bytes == 0u || (hal->page_bytes % 8u) != 0u || hal->page_bytes > RW_NVM_MAX_PAGE_BYTES ||
        max_payload == 0u || max_payload > RW_NVM_MAX_PAYLOAD) {
        return RW_E_CONFIG;
    }
    nvm->hal = *hal;
    nvm->max_payload = max_payload;
    nvm->slot_bytes = RW_NVM_HDR_BYTES + align8(max_payload) + RW_NVM_TRAILER_BYTES;
    nvm->slots_per_page = hal->page_bytes / nvm->slot_bytes;
    if (nvm->slots_per_page == 0u) {
        return RW_E_CONFIG;
    }
    nvm->wr_page = hal->n_pages - 1u;
    nvm->wr_slot = nvm->slots_per_page;
    return RW_OK;
}

static uint32_t slot_addr(const rw_nvm_t *nvm, uint32_t page, uint32_t slot)
{
    return page * nvm->hal.page_bytes + slot * nvm->slot_bytes;
}

static int hal_read(rw_nvm_t *nvm, uint32_t addr, uint8_t *buf, uint32_t len)
{
    int r = nvm->hal.read(nvm->hal.ctx, addr, buf, len);
    if (r < 0) {
        rw_sat_inc_u32(&nvm->diag.io_errors);
    }
    return r;
}

static int hal_program(rw_nvm_t *nvm, uint32_t addr, const uint8_t *buf, uint32_t len)
{
    int r = nvm->hal.program(nvm->hal.ctx, addr, buf, len);
    if (r < 0) {
        rw_sat_inc_u32(&nvm->diag.io_errors);
    } else {
        rw_sat_add_u32(&nvm->diag.program_units, len / nvm->hal.write_bytes);
    }
    return r;
}

/* 1 when len bytes at addr are all 0xFF, 0 when not, < 0 on a read error */
static int is_blank(rw_nvm_t *nvm, uint32_t addr, uint32_t len)
{
    uint8_t buf[CHUNK];
    uint32_t off;
    uint32_t i;
    for (off = 0u; off < len; off += CHUNK) {
        uint32_t n = min_u32(len - off, CHUNK);
        if (hal_read(nvm, addr + off, buf, n) < 0) {
            return -1;
        }
        for (i = 0u; i < n; ++i) {
            if (buf[i] != 0xFFu) {
                return 0;
            }
        }
    }
    return 1;
}

typedef enum { SLOT_BLANK = 0, SLOT_VALID = 1, SLOT_TORN = 2, SLOT_CORRUPT = 3, SLOT_IOERR = 4 } slot_kind_t;

/* classify one slot; for a valid one return its seq, len, fmt */
static slot_kind_t slot_check(rw_nvm_t *nvm, uint32_t page, uint32_t slot, uint32_t *seq, uint32_t *len,
                              uint16_t *fmt)
{
    uint8_t hdr[RW_NVM_HDR_BYTES];
    uint8_t buf[CHUNK];
    uint8_t tr[RW_NVM_TRAILER_BYTES];
    uint32_t a = slot_addr(nvm, page, slot);
    uint32_t s;
    uint32_t n;
    uint32_t off;
    uint32_t reg;
    if (hal_read(nvm, a, hdr, RW_NVM_HDR_BYTES) < 0 ||
        hal_read(nvm, a + nvm->slot_bytes - RW_NVM_TRAILER_BYTES, tr, RW_NVM_TRAILER_BYTES) < 0) {
        return SLOT_IOERR;
    }
    s = rw_le_get_u32(&hdr[4]);
    if (rw_le_get_u32(&tr[0]) != RW_NVM_COMMIT || rw_le_get_u32(&tr[4]) != ~s) {
        int bl = is_blank(nvm, a, nvm->slot_bytes);
        if (bl < 0) {
            return SLOT_IOERR;
        }
        return bl ? SLOT_BLANK : SLOT_TORN;
    }
    n = (uint32_t)hdr[8] | ((uint32_t)hdr[9] << 8);
    if (rw_le_get_u32(&hdr[0]) != RW_NVM_MAGIC || s == 0u || s == 0xFFFFFFFFu || n > nvm->max_payload) {
        return SLOT_CORRUPT;
    }
    reg = rw_crc32_update(0xFFFFFFFFu, hdr, 12u);
    for (off = 0u; off < n; off += CHUNK) {
        uint32_t k = min_u32(n - off, CHUNK);
        if (hal_read(nvm, a + RW_NVM_HDR_BYTES + off, buf, k) < 0) {
            return SLOT_IOERR;
        }
        reg = rw_crc32_update(reg, buf, k);
    }
    if ((reg ^ 0xFFFFFFFFu) != rw_le_get_u32(&hdr[12])) {
        return SLOT_CORRUPT;
    }
    *seq = s;
    *len = n;
    *fmt = (uint16_t)((uint32_t)hdr[10] | ((uint32_t)hdr[11] << 8));
    return SLOT_VALID;
}

rw_status_t rw_nvm_mount(rw_nvm_t *nvm, uint8_t *buf, uint32_t cap, uint32_t *len, uint16_t *fmt)
{
    uint32_t p;
    uint32_t s;
    uint32_t best_seq = 0u;
    uint32_t best_page = RW_NVM_NONE;
    uint32_t best_slot = 0u;
    uint32_t best_len = 0u;
    uint16_t best_fmt = 0u;
    uint32_t written = 0u;
    uint32_t i;
    if (nvm == NULL || buf == NULL || len == NULL || fmt == NULL || nvm->slots_per_page == 0u) {
        return RW_E_ARG;
    }
    *len = 0u;
    *fmt = 0u;
    if (cap < nvm->max_payload) {
        return RW_E_ARG;
    }
    rw_sat_inc_u32(&nvm->diag.mounts);
    nvm->mounted = 0u;
    nvm->fault = 0u;
    nvm->diag.valid = nvm->diag.corrupt = nvm->diag.torn = 0u;
    for (p = 0u; p < nvm->hal.n_pages; ++p) {
        for (s = 0u; s < nvm->slots_per_page; ++s) {
            uint32_t q = 0u;
            uint32_t n = 0u;
            uint16_t f = 0u;
            slot_kind_t k = slot_check(nvm, p, s, &q, &n, &f);
            if (k == SLOT_IOERR) {
                return RW_E_IO;
            }
            if (k != SLOT_BLANK) {
                written++;
            }
            if (k == SLOT_TORN) {
                rw_sat_inc_u32(&nvm->diag.torn);
            } else if (k == SLOT_CORRUPT) {
                rw_sat_inc_u32(&nvm->diag.corrupt);
            } else if (k == SLOT_VALID) {
                rw_sat_inc_u32(&nvm->diag.valid);
                if (q > best_seq) {
                    best_seq = q;
                    best_page = p;
                    best_slot = s;
                    best_len = n;
                    best_fmt = f;
                }
            } else {
                /* blank */
            }
        }
    }
    nvm->seq = best_seq;
    nvm->newest_page = best_page;
    if (best_page == RW_NVM_NONE) {
        nvm->wr_page = nvm->hal.n_pages - 1u; /* the first commit erases page 0 */
        nvm->wr_slot = nvm->slots_per_page;
        nvm->mounted = 1u;
        if (written != 0u) {
            nvm->fault = 1u;
            return RW_E_CORRUPT;
        }
        return RW_OK;
    }
    /* load the payload (the slot was just checked; a read error here is an I/O error) */
    if (best_len > 0u && hal_read(nvm, slot_addr(nvm, best_page, best_slot) + RW_NVM_HDR_BYTES, buf, best_len) < 0) {
        return RW_E_IO;
    }
    for (i = best_len; i < cap && i < nvm->max_payload; ++i) {
        buf[i] = 0u;
    }
    *len = best_len;
    *fmt = best_fmt;
    /* append after the newest record if the next slot is blank, else move on to a fresh page */
    nvm->wr_page = best_page;
    nvm->wr_slot = best_slot + 1u;
    if (nvm->wr_slot < nvm->slots_per_page) {
        int bl = is_blank(nvm, slot_addr(nvm, best_page, nvm->wr_slot), nvm->slot_bytes);
        if (bl < 0) {
            return RW_E_IO;
        }
        if (!bl) {
            nvm->wr_slot = nvm->slots_per_page;
        }
    }
    nvm->mounted = 1u;
    return RW_OK;
}

rw_status_t rw_nvm_adopt(rw_nvm_t *nvm, const rw_nvm_t *legacy)
{
    if (nvm == NULL || legacy == NULL || !legacy->mounted || legacy->seq == 0u || legacy->newest_page == RW_NVM_NONE ||
        legacy->hal.n_pages != nvm->hal.n_pages || legacy->hal.page_bytes != nvm->hal.page_bytes ||
        nvm->slots_per_page == 0u) {
        return RW_E_ARG;
    }
    nvm->seq = legacy->seq;
    nvm->newest_page = legacy->newest_page;
    nvm->wr_page = legacy->newest_page;
    nvm->wr_slot = nvm->slots_per_page; /* the next commit erases the page after it */
    nvm->fault = 0u;
    nvm->mounted = 1u;
    return RW_OK;
}

uint32_t rw_nvm_commit_units(const rw_nvm_t *nvm, uint32_t len)
{
    if (nvm == NULL || nvm->hal.write_bytes == 0u) {
        return 0u;
    }
    return (RW_NVM_HDR_BYTES + align8(len) + RW_NVM_TRAILER_BYTES) / nvm->hal.write_bytes;
}

/* program the slot: header, payload (0xFF-padded to 8), trailer last */
static int write_slot(rw_nvm_t *nvm, uint32_t a, const uint8_t *payload, uint32_t len, uint16_t fmt, uint32_t seq)
{
    uint8_t buf[CHUNK];
    uint32_t off;
    uint32_t i;
    uint32_t crc;
    rw_le_put_u32(&buf[0], RW_NVM_MAGIC);
    rw_le_put_u32(&buf[4], seq);
    buf[8] = (uint8_t)(len & 0xFFu);
    buf[9] = (uint8_t)(len >> 8);
    buf[10] = (uint8_t)(fmt & 0xFFu);
    buf[11] = (uint8_t)(fmt >> 8);
    crc = rw_crc32_update(0xFFFFFFFFu, buf, 12u);
    crc = rw_crc32_update(crc, payload, len) ^ 0xFFFFFFFFu;
    rw_le_put_u32(&buf[12], crc);
    if (hal_program(nvm, a, buf, RW_NVM_HDR_BYTES) < 0) {
        return -1;
    }
    for (off = 0u; off < len; off += CHUNK) {
        uint32_t n = min_u32(len - off, CHUNK);
        uint32_t n8 = align8(n);
        for (i = 0u; i < n8; ++i) {
            buf[i] = (i < n) ? payload[off + i] : 0xFFu;
        }
        if (hal_program(nvm, a + RW_NVM_HDR_BYTES + off, buf, n8) < 0) {
            return -1;
        }
    }
    rw_le_put_u32(&buf[0], RW_NVM_COMMIT);
    rw_le_put_u32(&buf[4], ~seq);
    return hal_program(nvm, a + nvm->slot_bytes - RW_NVM_TRAILER_BYTES, buf, RW_NVM_TRAILER_BYTES) < 0 ? -1 : 0;
}

rw_status_t rw_nvm_commit(rw_nvm_t *nvm, const uint8_t *payload, uint32_t len, uint16_t fmt)
{
    uint32_t page;
    uint32_t slot;
    uint32_t seq;
    uint32_t q = 0u;
    uint32_t n = 0u;
    uint16_t f = 0u;
    if (nvm == NULL || payload == NULL || !nvm->mounted || len > nvm->max_payload) {
        return RW_E_ARG;
    }
    if (nvm->seq >= 0xFFFFFFFEu) {
        return RW_E_FULL;
    }
    seq = nvm->seq + 1u;
    page = nvm->wr_page;
    slot = nvm->wr_slot;
    if (slot >= nvm->slots_per_page) {
        /* next page, but never the one holding the newest valid record: after a failed write into
         * a fresh page that page itself is reused (it holds nothing newer) */
        page = (nvm->wr_page + 1u) % nvm->hal.n_pages;
        if (page == nvm->newest_page) {
            page = nvm->wr_page;
        }
        if (nvm->hal.erase(nvm->hal.ctx, page) < 0) {
            rw_sat_inc_u32(&nvm->diag.io_errors);
            rw_sat_inc_u32(&nvm->diag.commit_errors);
            return RW_E_IO;
        }
        rw_sat_inc_u32(&nvm->diag.erases);
        if (is_blank(nvm, page * nvm->hal.page_bytes, nvm->hal.page_bytes) != 1) {
            rw_sat_inc_u32(&nvm->diag.commit_errors);
            return RW_E_IO;
        }
        slot = 0u;
        nvm->wr_page = page;
        nvm->wr_slot = 0u;
    }
    /* from here on a failure spoils this slot only: the next commit takes the next one */
    nvm->wr_slot = slot + 1u;
    if (write_slot(nvm, slot_addr(nvm, page, slot), payload, len, fmt, seq) != 0 ||
        slot_check(nvm, page, slot, &q, &n, &f) != SLOT_VALID || q != seq || n != len || f != fmt) {
        rw_sat_inc_u32(&nvm->diag.commit_errors);
        return RW_E_IO;
    }
    nvm->seq = seq;
    nvm->newest_page = page;
    rw_sat_inc_u32(&nvm->diag.commits);
    return RW_OK;
}
