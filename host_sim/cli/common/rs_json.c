/* JSON writer of the ringsim verbs.  See rs_json.h. */
#include "rs_json.h"

#include <math.h>
#include <stdlib.h>

/* the separator and the key of the next member */
static void member(rs_json_t *j, const char *key)
{
    if (j->depth > 0 && j->depth <= RS_JSON_DEPTH) {
        if (j->n[j->depth - 1]) {
            fputc(',', j->f);
        }
        j->n[j->depth - 1] = 1;
    }
    if (key != NULL) {
        fprintf(j->f, "\"%s\":", key);
    }
}

static void push(rs_json_t *j, char c)
{
    fputc(c, j->f);
    if (j->depth < RS_JSON_DEPTH) {
        j->n[j->depth] = 0;
    }
    j->depth++;
}

static void pop(rs_json_t *j, char c)
{
    fputc(c, j->f);
    j->depth--;
}

void rs_json_open(rs_json_t *j, FILE *f)
{
    j->f = f;
    j->depth = 0;
    push(j, '{');
}

void rs_json_close(rs_json_t *j)
{
    pop(j, '}');
    fputc('\n', j->f);
}

void rs_json_obj(rs_json_t *j, const char *key)
{
    member(j, key);
    push(j, '{');
}

void rs_json_obj_end(rs_json_t *j)
{
    pop(j, '}');
}

void rs_json_arr(rs_json_t *j, const char *key)
{
    member(j, key);
    push(j, '[');
}

void rs_json_arr_end(rs_json_t *j)
{
    pop(j, ']');
}

static void put_num(FILE *f, const char *fmt, double v)
{
    char b[40];
    if (!isfinite(v)) {
        fputs("null", f); /* JSON has no NaN or infinity: printf's "nan" / "-inf" would make it invalid */
        return;
    }
    if (fmt != RS_JSON_EXACT) {
        fprintf(f, fmt, v);
        return;
    }
    snprintf(b, sizeof b, "%.15g", v);
    if (strtod(b, NULL) != v) {
        snprintf(b, sizeof b, "%.17g", v);
    }
    fputs(b, f);
}

void rs_json_num(rs_json_t *j, const char *key, const char *fmt, double v)
{
    member(j, key);
    put_num(j->f, fmt, v);
}

void rs_json_int(rs_json_t *j, const char *key, long v)
{
    member(j, key);
    fprintf(j->f, "%ld", v);
}

void rs_json_bool(rs_json_t *j, const char *key, int v)
{
    member(j, key);
    fputs(v ? "true" : "false", j->f);
}

void rs_json_null(rs_json_t *j, const char *key)
{
    member(j, key);
    fputs("null", j->f);
}

void rs_json_str(rs_json_t *j, const char *key, const char *s)
{
    const char *c;
    member(j, key);
    if (s == NULL) {
        fputs("null", j->f);
        return;
    }
    fputc('"', j->f);
    for (c = s; *c != '\0'; ++c) {
        if (*c == '"' || *c == '\\') {
            fprintf(j->f, "\\%c", *c);
        } else if ((unsigned char)*c < 0x20) {
            fprintf(j->f, "\\u%04x", (unsigned)(unsigned char)*c);
        } else {
            fputc(*c, j->f);
        }
    }
    fputc('"', j->f);
}

void rs_json_nums(rs_json_t *j, const char *key, const char *fmt, const double *v, size_t n)
{
    size_t i;
    rs_json_arr(j, key);
    for (i = 0; i < n; ++i) {
        rs_json_num(j, NULL, fmt, v[i]);
    }
    rs_json_arr_end(j);
}
