/* walker_params.h - the parameter files of the reflex walker and the WalkMECH leg (examples
   and tests only: the library does no I/O). A file holds "name value" lines (walkmech.optimize.write_parameters writes
   them); '#' lines and blank lines are comments. */
#ifndef WALKER_PARAMS_H
#define WALKER_PARAMS_H

#include <stdio.h>
#include <string.h>

#include "../bodies.h"

/* Reads path, handing each "name value" line to set(obj, name, value), which returns 0 for a
   name it does not know: the number of names set, or -1 after a message "path:line: what" on
   stderr when the file does not open, a line is not "name number", or set refuses a name
   (`what` names the model in that message). */
static inline int params_read(const char *path, int (*set)(void *obj, const char *name, double v), void *obj,
                       const char *what)
{
    char line[256], name[64], rest[8];
    double v;
    int found = 0, n = 0;
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "%s: cannot open (run from the repository's top folder)\n", path);
        return -1;
    }
    while (fgets(line, sizeof line, f)) {
        const char *p = line;
        int c, long_line = 0;
        ++n;
        if (!strchr(line, '\n')) /* the rest of a long line: a comment's may be any length */
            while ((c = fgetc(f)) != EOF && c != '\n') long_line = 1;
        while (*p == ' ' || *p == '\t') ++p;
        if (*p == '#' || *p == '\n' || *p == '\r' || *p == '\0') continue;
        if (long_line) {
            fprintf(stderr, "%s:%d: line longer than %d characters\n", path, n, (int)sizeof line - 2);
            fclose(f);
            return -1;
        }
        if (sscanf(p, "%63s %lf %7s", name, &v, rest) != 2) {
            fprintf(stderr, "%s:%d: expected \"name number\": %s", path, n, line);
            fclose(f);
            return -1;
        }
        if (!set(obj, name, v)) {
            fprintf(stderr, "%s:%d: '%s' is not a parameter of %s\n", path, n, name, what);
            fclose(f);
            return -1;
        }
        ++found;
    }
    fclose(f);
    return found;
}

static inline int walker_params_set_(void *w, const char *name, double v)
{
    return wm_walker_param_set_named((wm_walker_t *)w, name, (wm_real)v);
}

/* Reads path into w (params_read): an amputee's p_* in an able-bodied walker's file, or a
   typo, is an error. */
static inline int walker_params_read(const char *path, wm_walker_t *w)
{
    return params_read(path, walker_params_set_, w, "this walker");
}

static inline int walkmech_leg_params_set_(void *m, const char *name, double v)
{
    return wm_walkmech_leg_param_set_named((wm_walkmech_leg_t *)m, name, (wm_real)v);
}

/* Reads path into the WalkMECH leg m (params_read; wm_walkmech_leg_param_name lists the
   names). */
static inline int walkmech_leg_params_read(const char *path, wm_walkmech_leg_t *m)
{
    return params_read(path, walkmech_leg_params_set_, m, "the WalkMECH leg");
}

#endif /* WALKER_PARAMS_H */
