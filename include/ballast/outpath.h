/* outpath.h - output names checked before any computation (libballast_io):
 * a name that cannot be written is refused before a long run, never after it.  Every function returns 0 or
 * fills err (BL_EINVAL: a name that can never work, BL_EIO: the file system
 * refuses it) with the name escaped. */
#ifndef BALLAST_OUTPATH_H
#define BALLAST_OUTPATH_H

#include "ballast/error.h"

/* An output file: "-" (standard output) is accepted; a name with a control
 * character, a loop of symbolic links, a directory, or a file that cannot be
 * created (no such folder, no permission) is refused. */
int bl_outpath_check(const char *path, bl_error *err);
/* An output folder (--out DIR): missing folders are created as `mkdir -p`
 * does; an existing non-directory, a name with a control character, or a
 * folder where no file can be created is refused.  "-" is accepted (the
 * report then goes to standard output). */
int bl_outdir_prepare(const char *dir, bl_error *err);
/* 1 when path writes to the standard output: "-", or the file, device or
 * pipe that file descriptor 1 is (/dev/stdout, /dev/fd/1). */
int bl_outpath_is_stdout(const char *path);

#endif
