/* walker_params.h - the reflex walker's parameter files (examples and tests only: the library
   does no I/O). A file holds "name value" lines (walkmech.optimize.write_parameters writes
   them); '#' lines and blank lines are comments. */
#ifndef WALKER_PARAMS_H
#define WALKER_PARAMS_H

#include <stdio.h>
#include <string.h>

#include "../bodies.h"

/* Reads path into w: the number of names set, or -1 after a message "path:line: what" on
   stderr when the file does not open, a line is not "name number", or a name is not one of
   this walker's parameters (an amputee's p_* in an able-bodied walker's file, a typo). */
static int walker_params_read(const char *path, wm_walker_t *w)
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
        if (!wm_walker_param_set_named(w, name, (wm_real)v)) {
            fprintf(stderr, "%s:%d: '%s' is not a parameter of this walker\n", path, n, name);
            fclose(f);
            return -1;
        }
        ++found;
    }
    fclose(f);
    return found;
}

#endif /* WALKER_PARAMS_H */
