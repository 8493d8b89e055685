/* anerr.h - return codes of the analysis library.
 *
 * They are also vmanalyze's exit status, so a library error passes
 * straight through to the shell:
 *   AN_OK      success
 *   AN_EFAIL   a failure that is not the input's fault (memory, I/O)
 *   AN_EINPUT  bad input: a key, a window outside the run, a missing or
 *              malformed dataset or attribute, an inconsistent frame.
 * Functions that can fail take (char *err, int errlen) and write one line
 * there naming the key or dataset and what is wrong. */
#ifndef VM_ANERR_H
#define VM_ANERR_H

#define AN_OK 0
#define AN_EFAIL 1
#define AN_EINPUT 2

#endif
