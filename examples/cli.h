/* cli.h - the command line the examples share: --help, positional arguments, errors. Not part
   of the library.

   An example calls cli_args() first: `--help` or `-h` prints its usage and exits 0; an unknown
   option (a word starting with '-') or more positional arguments than it takes prints an error
   and the usage on stderr and exits 2. cli_open_out() opens an output file or exits 1 naming
   it (an output that cannot be written is an error, never silence). */
#ifndef WM_EXAMPLES_CLI_H
#define WM_EXAMPLES_CLI_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Fills pos[0 .. max_pos-1] with the positional arguments in order (NULL where absent). */
static inline void cli_args(int argc, char **argv, const char *usage, int max_pos, const char **pos)
{
    const char *prog = argc > 0 && argv[0] ? strrchr(argv[0], '/') : NULL;
    int i, n = 0;
    prog = prog ? prog + 1 : argc > 0 && argv[0] ? argv[0] : "example";
    for (i = 0; i < max_pos; ++i) pos[i] = NULL;
    for (i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            printf("%s", usage);
            exit(0);
        }
        if (argv[i][0] == '-' && argv[i][1] != '\0') {
            fprintf(stderr, "%s: unknown option '%s'\n%s", prog, argv[i], usage);
            exit(2);
        }
        if (n >= max_pos) {
            fprintf(stderr, "%s: unexpected argument '%s'\n%s", prog, argv[i], usage);
            exit(2);
        }
        pos[n++] = argv[i];
    }
}

/* The one optional positional argument of an example that takes only [out.csv]. */
static inline const char *cli_output_arg(int argc, char **argv, const char *usage)
{
    const char *pos[1];
    cli_args(argc, argv, usage, 1, pos);
    return pos[0];
}

/* The number after option argv[i] (a finite number), or exit 2 with the usage when it is
   missing or not one. */
static inline double cli_number_arg(int argc, char **argv, int i, const char *usage)
{
    const char *prog = argc > 0 && argv[0] ? strrchr(argv[0], '/') : NULL;
    char *end;
    double v;
    prog = prog ? prog + 1 : argc > 0 && argv[0] ? argv[0] : "example";
    if (i + 1 >= argc) {
        fprintf(stderr, "%s: %s needs a number\n%s", prog, argv[i], usage);
        exit(2);
    }
    v = strtod(argv[i + 1], &end);
    if (end == argv[i + 1] || *end || !isfinite(v)) {
        fprintf(stderr, "%s: %s takes a number, not '%s'\n%s", prog, argv[i], argv[i + 1], usage);
        exit(2);
    }
    return v;
}

/* fopen(path, "w"), or exit 1 with a message naming the file; NULL path gives NULL. */
static inline FILE *cli_open_out(const char *path)
{
    FILE *f;
    if (!path) return NULL;
    if (!(f = fopen(path, "w"))) {
        fprintf(stderr, "cannot write %s\n", path);
        exit(1);
    }
    return f;
}

/* Opens the file beside an output CSV ("out.csv" with suffix "_joints" is "out_joints.csv"),
   or exits 1 naming it; NULL when out is NULL or does not end in ".csv". */
static inline FILE *sibling_out(const char *out, const char *suffix)
{
    char path[512];
    const size_t len = out ? strlen(out) : 0, extra = strlen(suffix);
    if (len <= 4 || strcmp(out + len - 4, ".csv") != 0) return NULL;
    if (len - 4 + extra + 5 > sizeof path) {
        fprintf(stderr, "%s: the path is too long for its sibling files\n", out);
        exit(1);
    }
    memcpy(path, out, len - 4);
    memcpy(path + len - 4, suffix, extra);
    strcpy(path + len - 4 + extra, ".csv");
    return cli_open_out(path);
}

/* Closes an output, or exits 1 when what was written did not reach the file. */
static inline void cli_close_out(FILE *f, const char *path)
{
    int bad;
    if (!f) return;
    bad = ferror(f);
    if (fclose(f) != 0 || bad) {
        fprintf(stderr, "writing %s failed\n", path ? path : "the output");
        exit(1);
    }
}

#endif
