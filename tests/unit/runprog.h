/* runprog.h - run a program as a child with a time limit (tests only).
 *
 * run(argv): argv[0] is a path; stdout and stderr go to /dev/null.  The
 * exit status, -sig when a signal ended it, EXIT_HANG when it ran longer
 * than HANG_S seconds (it is then killed).  copy(from, to): a byte copy. */
#ifndef VM_RUNPROG_H
#define VM_RUNPROG_H

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#define HANG_S 30.0
#define EXIT_HANG (-1000)

static inline double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Run argv (argv[0] a path) with output discarded.  Its exit status, -sig
 * when killed by a signal, EXIT_HANG when it ran out of time. */
static inline int run(char *const argv[])
{
    pid_t pid = fork();
    if (pid < 0) return -999;
    if (pid == 0) {
        int dn = open("/dev/null", O_WRONLY);
        if (dn >= 0) {
            dup2(dn, 1);
            dup2(dn, 2);
        }
        execv(argv[0], argv);
        _exit(127);
    }
    double t0 = now();
    for (;;) {
        int st;
        pid_t w = waitpid(pid, &st, WNOHANG);
        if (w == pid) return WIFEXITED(st) ? WEXITSTATUS(st) : -WTERMSIG(st);
        if (now() - t0 > HANG_S) {
            kill(pid, SIGKILL);
            waitpid(pid, &st, 0);
            return EXIT_HANG;
        }
        struct timespec ts = {0, 2000000};
        nanosleep(&ts, NULL);
    }
}

static inline int copy(const char *from, const char *to)
{
    FILE *a = fopen(from, "rb"), *b = fopen(to, "wb");
    char buf[1 << 15];
    size_t n;
    int rc = a && b ? 0 : -1;
    while (rc == 0 && (n = fread(buf, 1, sizeof buf, a)) > 0)
        if (fwrite(buf, 1, n, b) != n) rc = -1;
    if (a) fclose(a);
    if (b && fclose(b) != 0) rc = -1;
    return rc;
}

#endif
