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

/* Opens for writing the file beside an output CSV: "out.csv" with suffix "_winter" is
   "out_winter.csv". NULL when out is NULL, does not end in ".csv", or the file cannot open. */
static inline FILE *sibling_csv(const char *out, const char *suffix)
{
    char path[512];
    const size_t len = out ? strlen(out) : 0, extra = strlen(suffix);
    if (len <= 4 || len - 4 + extra + 5 > sizeof path || strcmp(out + len - 4, ".csv") != 0) return NULL;
    memcpy(path, out, len - 4);
    memcpy(path + len - 4, suffix, extra);
    strcpy(path + len - 4 + extra, ".csv");
    return fopen(path, "w");
}

/* Reads a CSV with '#' comment lines and one header line. Returns 0 on success. */
static inline int winter_load(const char *path, winter_table *t)
{
    char line[1024];
    int header_seen = 0;
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "cannot open %s (run from the repository's top folder)\n", path);
        return -1;
    }
    t->rows = t->cols = 0;
    while (fgets(line, sizeof line, f) && t->rows < WINTER_MAX_ROWS) {
        char *p = line;
        int c = 0;
        if (line[0] == '#' || line[0] == '\n') continue;
        if (!header_seen) {
            header_seen = 1;
            continue;
        }
        t->event[t->rows][0] = '\0';
        while (c < WINTER_MAX_COLS) {
            char *end;
            size_t len = strcspn(p, ",\r\n");
            double x = strtod(p, &end);
            if (end == p || end > p + len) { /* empty or text */
                x = NAN;
                if (len > 0 && len < sizeof t->event[0]) {
                    memcpy(t->event[t->rows], p, len);
                    t->event[t->rows][len] = '\0';
                }
            }
            t->v[t->rows][c++] = x;
            if (p[len] != ',') break;
            p += len + 1;
        }
        if (c > t->cols) t->cols = c;
        ++t->rows;
    }
    fclose(f);
    return t->rows > 0 ? 0 : -1;
}

/* Columns of winter2009_appA_frames.csv */
enum { W09_FRAME = 0, W09_TIME, W09_EVENT, W09_HIP, W09_KNEE, W09_ANKLE, W09_HIP_Y, W09_HAT_VX,
       W09_THIGH, W09_HAT, W09_FOOT };
/* Columns of winter1991_*_2pct.csv (means; the SD follows each) */
enum { W91_PCT = 0, W91_HIP = 1, W91_KNEE = 3, W91_ANKLE = 5, W91_HIP_MOMENT = 7,
       W91_KNEE_MOMENT = 9, W91_ANKLE_MOMENT = 11, W91_HIP_POWER = 13, W91_KNEE_POWER = 15,
       W91_ANKLE_POWER = 17, W91_GRF_Z = 19, W91_GRF_X = 21 };

#endif
