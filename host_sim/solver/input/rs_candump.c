/* candump -L lines; see rs_candump.h (format: can-utils lib.h parse_canframe, candump.c). */
#include "rs_candump.h"

#include <string.h>

#include "rs_util.h"

#define CAN_ERR_FLAG 0x20000000ul /* linux/can.h */

static int hexval(char c)
{
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    return -1;
}

/* "(SEC.FRAC)" at *p: the time [us]; 0 with *p past the ')' , or -1 */
static int parse_time(const char **p, uint64_t *t_us)
{
    const char *s = *p;
    uint64_t sec = 0;
    uint64_t us = 0;
    int nd = 0;
    int nf = 0;
    if (*s != '(') {
        return -1;
    }
    ++s;
    while (*s >= '0' && *s <= '9' && nd < 12) {
        sec = sec * 10u + (uint64_t)(*s - '0');
        ++s;
        ++nd;
    }
    if (nd == 0 || *s != '.') {
        return -1;
    }
    ++s;
    while (*s >= '0' && *s <= '9' && nf < 9) {
        if (nf < 6) {
            us = us * 10u + (uint64_t)(*s - '0');
        }
        ++s;
        ++nf;
    }
    if (nf == 0 || *s != ')') {
        return -1;
    }
    for (; nf < 6; ++nf) {
        us *= 10u;
    }
    *t_us = sec * 1000000u + us;
    *p = s + 1;
    return 0;
}

/* data bytes at s (hex pairs, '.' between them allowed) up to the end or '_': count, or -1 */
static int parse_data(const char *s, uint8_t *d, int max, const char **end)
{
    int n = 0;
    while (*s != '\0' && *s != '_') {
        int hi;
        int lo;
        if (*s == '.') {
            ++s;
            continue;
        }
        hi = hexval(s[0]);
        lo = hi >= 0 ? hexval(s[1]) : -1;
        if (lo < 0 || n == max) {
            return -1;
        }
        d[n++] = (uint8_t)(hi * 16 + lo);
        s += 2;
    }
    *end = s;
    return n;
}

static rs_status_t bad(char *why, size_t why_len, const char *msg)
{
    if (why != NULL && why_len > 0) {
        snprintf(why, why_len, "%s", msg);
    }
    return RS_E_SYNTAX;
}

rs_status_t rs_candump_parse(const char *line, rw_can_frame_t *f, char *iface, char *why, size_t why_len)
{
    const char *p = line;
    const char *q;
    const char *end = NULL;
    char frame[RS_CANDUMP_LINE_MAX];
    char *s;
    size_t k;
    unsigned long id = 0;
    int nid = 0;
    int n;
    memset(f, 0, sizeof *f);
    while (*p == ' ' || *p == '\t') {
        ++p;
    }
    if (parse_time(&p, &f->t_us) != 0) {
        (void)bad(why, why_len, "expected a timestamp '(SEC.USEC)'");
        return RS_E_VALUE;
    }
    while (*p == ' ' || *p == '\t') {
        ++p;
    }
    for (q = p; *q != '\0' && *q != ' ' && *q != '\t'; ++q) {
    }
    if (q == p || (size_t)(q - p) >= RS_CANDUMP_IFACE_MAX) {
        return bad(why, why_len, "expected an interface name after the timestamp");
    }
    if (iface != NULL) {
        memcpy(iface, p, (size_t)(q - p));
        iface[q - p] = '\0';
    }
    p = q;
    while (*p == ' ' || *p == '\t') {
        ++p;
    }
    k = strlen(p);
    if (k >= sizeof frame) {
        return bad(why, why_len, "frame longer than a CAN FD frame");
    }
    memcpy(frame, p, k + 1);
    s = rs_trim(frame);
    {
        /* an optional extra field after the frame (log2asc reads it; asc2log writes the direction R / T) */
        char *blank = strpbrk(s, " \t");
        if (blank != NULL) {
            char *x = blank;
            while (*x == ' ' || *x == '\t') {
                ++x;
            }
            if (strpbrk(x, " \t") != NULL) {
                return bad(why, why_len, "expected one frame 'ID#DATA' or 'ID##FDATA' and at most one field after it");
            }
            *blank = '\0';
        }
    }
    if (*s == '\0') {
        return bad(why, why_len, "expected one frame 'ID#DATA' or 'ID##FDATA' after the interface");
    }
    while (nid < 9 && hexval(s[nid]) >= 0) {
        id = id * 16u + (unsigned long)hexval(s[nid]);
        ++nid;
    }
    if (s[nid] != '#' || (nid != 3 && nid != 8)) {
        return bad(why, why_len, "expected an identifier of 3 or 8 hex digits and '#'");
    }
    s += nid + 1;
    if (nid == 8) {
        f->flags = (id & CAN_ERR_FLAG) ? RW_CAN_F_ERR : RW_CAN_F_EXT;
        f->id = (uint32_t)(id & 0x1FFFFFFFul);
    } else {
        if (id > 0x7FFul) {
            return bad(why, why_len, "11-bit identifier above 7FF");
        }
        f->id = (uint32_t)id;
    }
    if (*s == '#') {
        int fl = hexval(s[1]);
        if (fl < 0 || (f->flags & RW_CAN_F_ERR)) {
            return bad(why, why_len, "expected a CAN FD flags digit after '##'");
        }
        f->flags |= RW_CAN_F_FD | ((fl & 1) ? RW_CAN_F_BRS : 0u);
        n = parse_data(s + 2, f->data, (int)RW_CAN_MAX_DLEN, &end);
        if (n < 0 || *end != '\0' || !rw_can_len_valid((uint8_t)n, 1)) {
            return bad(why, why_len, "expected 0..8, 12, 16, 20, 24, 32, 48 or 64 data bytes (hex pairs)");
        }
        f->len = (uint8_t)n;
        return RS_OK;
    }
    if ((*s == 'R' || *s == 'r') && !(f->flags & RW_CAN_F_ERR)) {
        f->flags |= RW_CAN_F_RTR;
        ++s;
        if (*s >= '0' && *s <= '8') {
            f->len = (uint8_t)(*s - '0');
            ++s;
        }
        if (*s == '_' && f->len == 8u && hexval(s[1]) >= 9 && s[2] == '\0') {
            s += 2;
        }
        return *s == '\0' ? RS_OK : bad(why, why_len, "expected 'R' and a length 0..8 for a remote frame");
    }
    n = parse_data(s, f->data, 8, &end);
    if (n < 0 || (*end == '_' && !(n == 8 && hexval(end[1]) >= 9 && end[2] == '\0')) ||
        (*end != '_' && *end != '\0')) {
        return bad(why, why_len, "expected 0..8 data bytes (hex pairs) in a classic frame");
    }
    f->len = (uint8_t)n;
    return RS_OK;
}

int rs_candump_format(char *buf, size_t n, uint64_t t_us, const char *iface, const rw_can_frame_t *f)
{
    static const char hex[] = "0123456789ABCDEF";
    int w;
    size_t at;
    unsigned i;
    if (f->flags & RW_CAN_F_ERR) {
        w = snprintf(buf, n, "(%010llu.%06llu) %s %08lX#", (unsigned long long)(t_us / 1000000u),
                     (unsigned long long)(t_us % 1000000u), iface, (unsigned long)(f->id | CAN_ERR_FLAG));
    } else if (f->flags & RW_CAN_F_EXT) {
        w = snprintf(buf, n, "(%010llu.%06llu) %s %08lX#", (unsigned long long)(t_us / 1000000u),
                     (unsigned long long)(t_us % 1000000u), iface, (unsigned long)f->id);
    } else {
        w = snprintf(buf, n, "(%010llu.%06llu) %s %03lX#", (unsigned long long)(t_us / 1000000u),
                     (unsigned long long)(t_us % 1000000u), iface, (unsigned long)f->id);
    }
    if (w < 0 || (size_t)w + 3u + (size_t)2u * f->len >= n) {
        return -1;
    }
    at = (size_t)w;
    if (f->flags & RW_CAN_F_FD) {
        buf[at++] = '#';
        buf[at++] = (f->flags & RW_CAN_F_BRS) ? '1' : '0';
    } else if (f->flags & RW_CAN_F_RTR) {
        buf[at++] = 'R';
        if (f->len > 0u) {
            buf[at++] = hex[f->len & 15u];
        }
        buf[at] = '\0';
        return (int)at;
    }
    for (i = 0; i < f->len; ++i) {
        buf[at++] = hex[f->data[i] >> 4];
        buf[at++] = hex[f->data[i] & 15u];
    }
    buf[at] = '\0';
    return (int)at;
}

rs_status_t rs_candump_write(FILE *out, uint64_t t_us, const char *iface, const rw_can_frame_t *f)
{
    char line[RS_CANDUMP_LINE_MAX];
    if (rs_candump_format(line, sizeof line, t_us, iface, f) < 0) {
        return RS_E_ARG;
    }
    return fprintf(out, "%s\n", line) < 0 ? RS_E_IO : RS_OK;
}
