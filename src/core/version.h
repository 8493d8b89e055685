/* version.h - the version of the programs and the commit they were built
 * from (the Makefile passes VM_GIT_COMMIT, "-dirty" when src/ differed).
 * The trajectory format has its own version (trajio.h). */
#ifndef VM_VERSION_H
#define VM_VERSION_H

#define VM_VERSION "0.1"
#ifndef VM_GIT_COMMIT
#define VM_GIT_COMMIT "unknown"
#endif

#endif
