/**
 * @file rs_json.h
 * @brief The JSON writer of the ringsim verbs: one object on one line,
 *        members in call order, commas and nesting handled here.
 *
 * Numbers are written with the printf format the caller names (one double
 * conversion, e.g. "%.6g", "%.3e": the verbs' documented precisions), or
 * with RS_JSON_EXACT, the shortest of %.15g / %.17g that reads back as the
 * same double; a non-finite value is null in either case (JSON has no NaN).  Strings are escaped
 * (quote, backslash, control characters).  Keys are plain ASCII literals.
 *
 * Ownership: the caller owns the rs_json_t and the FILE; nothing is
 * allocated.  Nesting deeper than RS_JSON_DEPTH is a programming error
 * (further levels are written without commas).
 */
#ifndef RS_JSON_H
#define RS_JSON_H

#include <stddef.h>
#include <stdio.h>

#define RS_JSON_DEPTH 8
/** Number format: shortest exact round trip, null when not finite. */
#define RS_JSON_EXACT NULL

typedef struct {
    FILE *f;
    int depth;                       /**< open containers (the top object is 1) */
    unsigned char n[RS_JSON_DEPTH];  /**< 1 once a level holds a member (the next one needs a comma) */
} rs_json_t;

/** Start the top-level object on f: '{'. */
void rs_json_open(rs_json_t *j, FILE *f);
/** End the top-level object: "}\n". */
void rs_json_close(rs_json_t *j);

/* Members: key is the member name inside an object, NULL for an array element. */
void rs_json_obj(rs_json_t *j, const char *key);
void rs_json_obj_end(rs_json_t *j);
void rs_json_arr(rs_json_t *j, const char *key);
void rs_json_arr_end(rs_json_t *j);
void rs_json_num(rs_json_t *j, const char *key, const char *fmt, double v);
void rs_json_int(rs_json_t *j, const char *key, long v);
void rs_json_bool(rs_json_t *j, const char *key, int v);
void rs_json_null(rs_json_t *j, const char *key);
/** s NULL writes null. */
void rs_json_str(rs_json_t *j, const char *key, const char *s);
/** An array of n numbers in one format. */
void rs_json_nums(rs_json_t *j, const char *key, const char *fmt, const double *v, size_t n);

#endif /* RS_JSON_H */
