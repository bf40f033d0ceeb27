/* RAM NVM backend with power-cut injection.  See nvm_ram.h. */
#include "nvm_ram.h"

static uint32_t xorshift(uint32_t *s)
{
    uint32_t x = *s;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    *s = x;
    return x;
}

rw_status_t rw_nvm_ram_init(rw_nvm_ram_t *ram, uint8_t *mem, uint32_t page_bytes, uint32_t n_pages,
                            uint32_t write_bytes)
{
    if (ram == NULL || mem == NULL || page_bytes == 0u || n_pages == 0u ||
        (write_bytes != 1u && write_bytes != 2u && write_bytes != 4u && write_bytes != 8u) ||
        (page_bytes % write_bytes) != 0u || page_bytes > UINT32_MAX / n_pages) {
        return RW_E_ARG;
    }
    ram->mem = mem;
    ram->page_bytes = page_bytes;
    ram->n_pages = n_pages;
    ram->write_bytes = write_bytes;
    ram->ops = 0u;
    ram->cut_at = 0u;
    ram->rng = 0x9E3779B9u;
    ram->n_erase = ram->n_program_units = ram->n_read = 0u;
    ram->tear = 0u;
    ram->powered = 1u;
    ram->pad_[0] = ram->pad_[1] = 0u;
    return RW_OK;
}

void rw_nvm_ram_fill(rw_nvm_ram_t *ram, uint8_t v)
{
    uint32_t i;
    uint32_t n;
    if (ram == NULL) {
        return;
    }
    n = ram->page_bytes * ram->n_pages;
    for (i = 0u; i < n; ++i) {
        ram->mem[i] = v;
    }
}

void rw_nvm_ram_arm(rw_nvm_ram_t *ram, uint32_t cut_at, uint8_t tear, uint32_t seed)
{
    if (ram == NULL) {
        return;
    }
    ram->ops = 0u;
    ram->cut_at = cut_at;
    ram->tear = tear;
    ram->rng = seed != 0u ? seed : 0x9E3779B9u;
    ram->powered = 1u;
}

void rw_nvm_ram_power_on(rw_nvm_ram_t *ram)
{
    if (ram == NULL) {
        return;
    }
    ram->powered = 1u;
    ram->cut_at = 0u;
}

/* count one operation; 1 = do it fully, 0 = this one is the cut (power is lost) */
static int op_begin(rw_nvm_ram_t *ram)
{
    ram->ops++;
    if (ram->cut_at != 0u && ram->ops == ram->cut_at) {
        ram->powered = 0u;
        return 0;
    }
    return 1;
}

static int ram_read(void *ctx, uint32_t addr, uint8_t *buf, uint32_t len)
{
    rw_nvm_ram_t *ram = (rw_nvm_ram_t *)ctx;
    uint32_t i;
    if (ram == NULL || buf == NULL || addr > ram->page_bytes * ram->n_pages ||
        len > ram->page_bytes * ram->n_pages - addr) {
        return RW_E_ARG;
    }
    if (!ram->powered) {
        return RW_E_IO;
    }
    ram->n_read++;
    for (i = 0u; i < len; ++i) {
        buf[i] = ram->mem[addr + i];
    }
    return RW_OK;
}

static int ram_program(void *ctx, uint32_t addr, const uint8_t *buf, uint32_t len)
{
    rw_nvm_ram_t *ram = (rw_nvm_ram_t *)ctx;
    uint32_t u;
    uint32_t i;
    if (ram == NULL || buf == NULL || addr > ram->page_bytes * ram->n_pages ||
        len > ram->page_bytes * ram->n_pages - addr || (addr % ram->write_bytes) != 0u ||
        (len % ram->write_bytes) != 0u) {
        return RW_E_ARG;
    }
    if (!ram->powered) {
        return RW_E_IO;
    }
    for (u = 0u; u < len; u += ram->write_bytes) {
        if (!op_begin(ram)) {
            if (ram->tear) { /* clear only a random subset of the bits this unit should clear */
                for (i = 0u; i < ram->write_bytes; ++i) {
                    uint8_t m = (uint8_t)(xorshift(&ram->rng) & 0xFFu);
                    ram->mem[addr + u + i] &= (uint8_t)(buf[u + i] | (uint8_t)~m);
                }
            }
            return RW_E_IO;
        }
        ram->n_program_units++;
        for (i = 0u; i < ram->write_bytes; ++i) {
            ram->mem[addr + u + i] &= buf[u + i];
        }
    }
    return RW_OK;
}

static int ram_erase(void *ctx, uint32_t page)
{
    rw_nvm_ram_t *ram = (rw_nvm_ram_t *)ctx;
    uint32_t i;
    uint8_t *p;
    if (ram == NULL || page >= ram->n_pages) {
        return RW_E_ARG;
    }
    if (!ram->powered) {
        return RW_E_IO;
    }
    p = &ram->mem[(size_t)page * ram->page_bytes];
    if (!op_begin(ram)) {
        if (ram->tear) { /* an interrupted erase: a random subset of the bits is set */
            for (i = 0u; i < ram->page_bytes; ++i) {
                p[i] |= (uint8_t)(xorshift(&ram->rng) & 0xFFu);
            }
        }
        return RW_E_IO;
    }
    ram->n_erase++;
    for (i = 0u; i < ram->page_bytes; ++i) {
        p[i] = 0xFFu;
    }
    return RW_OK;
}

void rw_nvm_ram_hal(rw_nvm_ram_t *ram, rw_hal_nvm_t *nvm)
{
    if (ram == NULL || nvm == NULL) {
        return;
    }
    nvm->ctx = ram;
    nvm->read = ram_read;
    nvm->program = ram_program;
    nvm->erase = ram_erase;
    nvm->page_bytes = ram->page_bytes;
    nvm->n_pages = ram->n_pages;
    nvm->write_bytes = ram->write_bytes;
}
