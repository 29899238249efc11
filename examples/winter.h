/* winter.h - loaders of the reference gait data in data/ (provenance in data/README.md and in
   each CSV's comment lines), shared by the examples. Not part of the library. */
#ifndef WM_EXAMPLES_WINTER_H
#define WM_EXAMPLES_WINTER_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WINTER_MAX_ROWS 128
#define WINTER_MAX_COLS 24

typedef struct winter_table {
    int rows, cols;
    double v[WINTER_MAX_ROWS][WINTER_MAX_COLS]; /* NAN for an empty or text field */
    char event[WINTER_MAX_ROWS][8];             /* third column of the 2009 frames file */
} winter_table;

/* Reads a CSV with '#' comment lines and one header line. Every data row has the header's
   number of fields, each a number, except in a column named "event" (a gait event's name, or
   empty). Returns 0 on success; otherwise -1 after a message naming the file and the line. */
static inline int winter_load(const char *path, winter_table *t)
{
    char line[1024];
    int header_seen = 0, n_line = 0, event_col = -1, bad = 0;
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "cannot open %s (run from the repository's top folder)\n", path);
        return -1;
    }
    t->rows = t->cols = 0;
    while (!bad && fgets(line, sizeof line, f)) {
        char *p = line;
        int c = 0;
        ++n_line;
        if (!strchr(line, '\n') && !feof(f)) {
            fprintf(stderr, "%s:%d: line longer than %d characters\n", path, n_line, (int)sizeof line - 2);
            bad = 1;
            break;
        }
        if (line[0] == '#' || line[0] == '\n' || (line[0] == '\r' && line[1] == '\n')) continue;
        if (!header_seen) { /* the header: its field count, and where the event names are */
            header_seen = 1;
            for (;;) {
                const size_t len = strcspn(p, ",\r\n");
                if (len == 5 && !strncmp(p, "event", 5)) event_col = c;
                ++c;
                if (p[len] != ',') break;
                p += len + 1;
            }
            if (c > WINTER_MAX_COLS) {
                fprintf(stderr, "%s:%d: %d columns, at most %d\n", path, n_line, c, WINTER_MAX_COLS);
                bad = 1;
            }
            t->cols = c;
            continue;
        }
        if (t->rows >= WINTER_MAX_ROWS) {
            fprintf(stderr, "%s:%d: more than %d data rows\n", path, n_line, WINTER_MAX_ROWS);
            bad = 1;
            break;
        }
        t->event[t->rows][0] = '\0';
        for (;;) {
            char *end;
            const size_t len = strcspn(p, ",\r\n");
            double x = strtod(p, &end);
            if (c >= t->cols) {
                c = t->cols + 1;
                break;
            }
            if (c == event_col) {
                x = NAN;
                if (len >= sizeof t->event[0]) {
                    fprintf(stderr, "%s:%d: event name longer than %d characters\n", path, n_line,
                            (int)sizeof t->event[0] - 1);
                    bad = 1;
                    break;
                }
                memcpy(t->event[t->rows], p, len);
                t->event[t->rows][len] = '\0';
            } else if (len == 0 || end != p + len || !isfinite(x)) {
                fprintf(stderr, "%s:%d: field %d is not a number: '%.*s'\n", path, n_line, c + 1,
                        (int)(len < 40 ? len : 40), p);
                bad = 1;
                break;
            }
            t->v[t->rows][c++] = x;
            if (p[len] != ',') break;
            p += len + 1;
        }
        if (!bad && c != t->cols) {
            fprintf(stderr, "%s:%d: %s fields, the header has %d\n", path, n_line,
                    c > t->cols ? "more" : "fewer", t->cols);
            bad = 1;
        }
        if (!bad) ++t->rows;
    }
    fclose(f);
    if (!bad && t->rows == 0) {
        fprintf(stderr, "%s: no data rows\n", path);
        bad = 1;
    }
    return bad ? -1 : 0;
}

/* winter_load, and at least min_rows data rows of min_cols columns (a partial file is an
   error naming it). */
static inline int winter_load_rows(const char *path, winter_table *t, int min_rows, int min_cols)
{
    if (winter_load(path, t) != 0) return -1;
    if (t->rows < min_rows || t->cols < min_cols) {
        fprintf(stderr, "%s: %d data rows of %d columns, %d of %d needed\n", path, t->rows, t->cols,
                min_rows, min_cols);
        return -1;
    }
    return 0;
}

/* Columns of winter2009_appA_frames.csv */
enum { W09_FRAME = 0, W09_TIME, W09_EVENT, W09_HIP, W09_KNEE, W09_ANKLE, W09_HIP_Y, W09_HAT_VX,
       W09_THIGH, W09_HAT, W09_FOOT, W09_COLS };
/* Columns of winter1991_*_2pct.csv (means; the SD follows each) */
enum { W91_PCT = 0, W91_HIP = 1, W91_KNEE = 3, W91_ANKLE = 5, W91_HIP_MOMENT = 7,
       W91_KNEE_MOMENT = 9, W91_ANKLE_MOMENT = 11, W91_HIP_POWER = 13, W91_KNEE_POWER = 15,
       W91_ANKLE_POWER = 17, W91_GRF_Z = 19, W91_GRF_X = 21, W91_COLS = 23 };

#endif
