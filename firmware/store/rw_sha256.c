/* SHA-256 and HMAC-SHA-256.  See rw_sha256.h; constants from FIPS 180-4 sections 4.2.2 and 5.3.3. */
#include "rw_sha256.h"

static const uint32_t rw_sha256_k[64] = {
    0x428a2f98u, 0x71374491u, 0xb5c0fbcfu, 0xe9b5dba5u, 0x3956c25bu, 0x59f111f1u, 0x923f82a4u, 0xab1c5ed5u,
    0xd807aa98u, 0x12835b01u, 0x243185beu, 0x550c7dc3u, 0x72be5d74u, 0x80deb1feu, 0x9bdc06a7u, 0xc19bf174u,
    0xe49b69c1u, 0xefbe4786u, 0x0fc19dc6u, 0x240ca1ccu, 0x2de92c6fu, 0x4a7484aau, 0x5cb0a9dcu, 0x76f988dau,
    0x983e5152u, 0xa831c66du, 0xb00327c8u, 0xbf597fc7u, 0xc6e00bf3u, 0xd5a79147u, 0x06ca6351u, 0x14292967u,
    0x27b70a85u, 0x2e1b2138u, 0x4d2c6dfcu, 0x53380d13u, 0x650a7354u, 0x766a0abbu, 0x81c2c92eu, 0x92722c85u,
    0xa2bfe8a1u, 0xa81a664bu, 0xc24b8b70u, 0xc76c51a3u, 0xd192e819u, 0xd6990624u, 0xf40e3585u, 0x106aa070u,
    0x19a4c116u, 0x1e376c08u, 0x2748774cu, 0x34b0bcb5u, 0x391c0cb3u, 0x4ed8aa4au, 0x5b9cca4fu, 0x682e6ff3u,
    0x748f82eeu, 0x78a5636fu, 0x84c87814u, 0x8cc70208u, 0x90befffau, 0xa4506cebu, 0xbef9a3f7u, 0xc67178f2u};

static uint32_t ror(uint32_t x, uint32_t n)
{
    return (x >> n) | (x << (32u - n));
}

static void compress(uint32_t h[8], const uint8_t *blk)
{
    uint32_t w[64];
    uint32_t a, b, c, d, e, f, g, k;
    uint32_t i;
    for (i = 0u; i < 16u; ++i) {
        const uint8_t *q = &blk[(size_t)i * 4u];
        w[i] = ((uint32_t)q[0] << 24) | ((uint32_t)q[1] << 16) | ((uint32_t)q[2] << 8) | (uint32_t)q[3];
    }
    for (i = 16u; i < 64u; ++i) {
        uint32_t s0 = ror(w[i - 15u], 7u) ^ ror(w[i - 15u], 18u) ^ (w[i - 15u] >> 3);
        uint32_t s1 = ror(w[i - 2u], 17u) ^ ror(w[i - 2u], 19u) ^ (w[i - 2u] >> 10);
        w[i] = w[i - 16u] + s0 + w[i - 7u] + s1;
    }
    a = h[0];
    b = h[1];
    c = h[2];
    d = h[3];
    e = h[4];
    f = h[5];
    g = h[6];
    k = h[7];
    for (i = 0u; i < 64u; ++i) {
        uint32_t t1 = k + (ror(e, 6u) ^ ror(e, 11u) ^ ror(e, 25u)) + ((e & f) ^ (~e & g)) + rw_sha256_k[i] + w[i];
        uint32_t t2 = (ror(a, 2u) ^ ror(a, 13u) ^ ror(a, 22u)) + ((a & b) ^ (a & c) ^ (b & c));
        k = g;
        g = f;
        f = e;
        e = d + t1;
        d = c;
        c = b;
        b = a;
        a = t1 + t2;
    }
    h[0] += a;
    h[1] += b;
    h[2] += c;
    h[3] += d;
    h[4] += e;
    h[5] += f;
    h[6] += g;
    h[7] += k;
    rw_wipe(w, (uint32_t)sizeof w);
}

void rw_sha256_init(rw_sha256_t *c)
{
    static const uint32_t h0[8] = {0x6a09e667u, 0xbb67ae85u, 0x3c6ef372u, 0xa54ff53au,
                                   0x510e527fu, 0x9b05688cu, 0x1f83d9abu, 0x5be0cd19u};
    uint32_t i;
    if (c == NULL) {
        return;
    }
    for (i = 0u; i < 8u; ++i) {
        c->h[i] = h0[i];
    }
    for (i = 0u; i < RW_SHA256_BLOCK; ++i) {
        c->buf[i] = 0u;
    }
    c->n_bytes = 0u;
    c->fill = 0u;
    c->pad_ = 0u;
}

void rw_sha256_update(rw_sha256_t *c, const uint8_t *data, uint32_t len)
{
    uint32_t i;
    if (c == NULL || data == NULL) {
        return;
    }
    c->n_bytes += len;
    for (i = 0u; i < len; ++i) {
        c->buf[c->fill++] = data[i];
        if (c->fill == RW_SHA256_BLOCK) {
            compress(c->h, c->buf);
            c->fill = 0u;
        }
    }
}

void rw_sha256_final(rw_sha256_t *c, uint8_t out[RW_SHA256_BYTES])
{
    uint64_t bits;
    uint32_t i;
    if (c == NULL || out == NULL) {
        return;
    }
    bits = c->n_bytes * 8u;
    c->buf[c->fill++] = 0x80u;
    if (c->fill > 56u) {
        while (c->fill < RW_SHA256_BLOCK) {
            c->buf[c->fill++] = 0u;
        }
        compress(c->h, c->buf);
        c->fill = 0u;
    }
    while (c->fill < 56u) {
        c->buf[c->fill++] = 0u;
    }
    for (i = 0u; i < 8u; ++i) {
        c->buf[56u + i] = (uint8_t)(bits >> (56u - 8u * i));
    }
    compress(c->h, c->buf);
    for (i = 0u; i < 8u; ++i) {
        uint8_t *q = &out[(size_t)i * 4u];
        q[0] = (uint8_t)(c->h[i] >> 24);
        q[1] = (uint8_t)(c->h[i] >> 16);
        q[2] = (uint8_t)(c->h[i] >> 8);
        q[3] = (uint8_t)c->h[i];
    }
    rw_wipe(c, (uint32_t)sizeof *c);
}

void rw_sha256(const uint8_t *data, uint32_t len, uint8_t out[RW_SHA256_BYTES])
{
    rw_sha256_t c;
    rw_sha256_init(&c);
    rw_sha256_update(&c, data, len);
    rw_sha256_final(&c, out);
}

void rw_hmac_sha256_init(rw_hmac_sha256_t *c, const uint8_t *key, uint32_t key_len)
{
    uint8_t k[RW_SHA256_BLOCK];
    uint8_t ipad[RW_SHA256_BLOCK];
    uint32_t i;
    if (c == NULL) {
        return;
    }
    for (i = 0u; i < RW_SHA256_BLOCK; ++i) {
        k[i] = 0u;
    }
    if (key != NULL && key_len > RW_SHA256_BLOCK) {
        rw_sha256(key, key_len, k);
    } else if (key != NULL) {
        for (i = 0u; i < key_len; ++i) {
            k[i] = key[i];
        }
    } else {
        /* NULL key: the all-zero key */
    }
    for (i = 0u; i < RW_SHA256_BLOCK; ++i) {
        ipad[i] = (uint8_t)(k[i] ^ 0x36u);
        c->opad_key[i] = (uint8_t)(k[i] ^ 0x5Cu);
    }
    rw_sha256_init(&c->inner);
    rw_sha256_update(&c->inner, ipad, RW_SHA256_BLOCK);
    rw_sha256_init(&c->outer);
    rw_wipe(k, (uint32_t)sizeof k);
    rw_wipe(ipad, (uint32_t)sizeof ipad);
}

void rw_hmac_sha256_update(rw_hmac_sha256_t *c, const uint8_t *data, uint32_t len)
{
    if (c == NULL) {
        return;
    }
    rw_sha256_update(&c->inner, data, len);
}

void rw_hmac_sha256_final(rw_hmac_sha256_t *c, uint8_t out[RW_SHA256_BYTES])
{
    uint8_t ih[RW_SHA256_BYTES];
    if (c == NULL || out == NULL) {
        return;
    }
    rw_sha256_final(&c->inner, ih);
    rw_sha256_update(&c->outer, c->opad_key, RW_SHA256_BLOCK);
    rw_sha256_update(&c->outer, ih, RW_SHA256_BYTES);
    rw_sha256_final(&c->outer, out);
    rw_wipe(ih, (uint32_t)sizeof ih);
    rw_wipe(c, (uint32_t)sizeof *c);
}

void rw_hmac_sha256(const uint8_t *key, uint32_t key_len, const uint8_t *data, uint32_t len,
                    uint8_t out[RW_SHA256_BYTES])
{
    rw_hmac_sha256_t c;
    rw_hmac_sha256_init(&c, key, key_len);
    rw_hmac_sha256_update(&c, data, len);
    rw_hmac_sha256_final(&c, out);
}

int rw_ct_equal(const uint8_t *a, const uint8_t *b, uint32_t n)
{
    uint32_t i;
    uint8_t d = 0u;
    if (a == NULL || b == NULL) {
        return 0;
    }
    for (i = 0u; i < n; ++i) {
        d = (uint8_t)(d | (uint8_t)(a[i] ^ b[i]));
    }
    return d == 0u;
}

void rw_wipe(void *p, uint32_t n)
{
    volatile uint8_t *v = (volatile uint8_t *)p;
    uint32_t i;
    if (p == NULL) {
        return;
    }
    for (i = 0u; i < n; ++i) {
        v[i] = 0u;
    }
}
