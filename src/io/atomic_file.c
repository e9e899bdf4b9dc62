/* atomic_file.c - temp-and-rename file writing and the writability check. */
#include "atomic_file.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <stdatomic.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ballast/output.h"

static atomic_uint tmp_counter;

/* The temporary name is short and of fixed length in the directory of path
 * (".ballast-<pid>-<n>.tmp"), so an output name that is valid (up to
 * NAME_MAX bytes) stays valid however long it is. */
int bl_afile_tmpname(const char *path, char *buf, size_t len) {
  unsigned n = atomic_fetch_add(&tmp_counter, 1u);
  const char *slash = strrchr(path, '/');
  int dlen = slash ? (int)(slash - path) + 1 : 0; /* the directory with its '/' */
  int k = snprintf(buf, len, "%.*s.ballast-%ld-%u.tmp", dlen, path, (long)getpid(), n);
  return (k < 0 || (size_t)k >= len) ? -1 : 0;
}

/* Open a fresh temporary file next to path; returns the fd or -1 (errno). */
static int open_tmp(const char *path, char *tmp, size_t len) {
  for (int tries = 0; tries < 100; tries++) {
    if (bl_afile_tmpname(path, tmp, len) != 0) {
      errno = ENAMETOOLONG;
      return -1;
    }
    /* 0666 so the umask decides, as for any file the user creates */
    int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  return -1;
}

void bl_afile_resolve(const char *path, char *out, size_t len) {
  snprintf(out, len, "%s", path);
  for (int depth = 0; depth < 40; depth++) { /* 40: the kernel's own limit on link chains */
    struct stat lst;
    if (lstat(out, &lst) != 0 || !S_ISLNK(lst.st_mode)) return;
    char link[PATH_MAX], next[PATH_MAX * 2];
    ssize_t n = readlink(out, link, sizeof link - 1);
    if (n <= 0) return;
    link[n] = '\0';
    const char *slash = strrchr(out, '/');
    if (link[0] == '/' || !slash)
      snprintf(next, sizeof next, "%s", link);
    else
      snprintf(next, sizeof next, "%.*s/%s", (int)(slash - out), out, link);
    if (strlen(next) >= len) return;
    snprintf(out, len, "%s", next);
  }
}

int bl_afile_is_stdout(const char *path) { return path && strcmp(path, "-") == 0; }

static int check_target(const char *path, bl_error *err) {
  if (!path || !*path) return bl_error_set(err, BL_EINVAL, "output file name is empty");
  if (bl_afile_is_stdout(path)) return 0;
  struct stat st;
  if (stat(path, &st) != 0 && errno == ELOOP) /* never replace a link loop by a regular file */
    return bl_error_set(err, BL_EINVAL, "cannot write '%s': %s (a loop of symbolic links)", path, strerror(ELOOP));
  if (stat(path, &st) == 0) {
    if (S_ISDIR(st.st_mode))
      return bl_error_set(err, BL_EIO, "cannot write '%s': it is a directory", path);
    if (access(path, W_OK) != 0)
      return bl_error_set(err, BL_EIO, "cannot write '%s': %s", path, strerror(errno));
  }
  return 0;
}

int bl_afile_open(bl_afile *a, const char *path, bl_error *err) {
  memset(a, 0, sizeof *a);
  int rc = check_target(path, err);
  if (rc) return rc;
  if (strlen(path) >= sizeof a->path)
    return bl_error_set(err, BL_EIO, "cannot write '%.200s...': file name too long", path);
  strcpy(a->path, path);
  if (bl_afile_is_stdout(path)) { /* "-": standard output, written in place and left open */
    a->f = stdout;
    a->is_stdout = 1;
    return 0;
  }
  struct stat st;
  if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
    /* a device, FIFO or socket (/dev/stdout, a pipe): written in place, never
     * replaced; opened by the name given, since the link /dev/stdout names
     * "pipe:[...]", which is no path */
    int fd = open(path, O_WRONLY | O_CLOEXEC);
    if (fd < 0 || !(a->f = fdopen(fd, "w"))) {
      int e = errno;
      if (fd >= 0) close(fd);
      return bl_error_set(err, BL_EIO, "cannot write '%s': %s", path, strerror(e));
    }
    a->tmp[0] = '\0';
    return 0;
  }
  /* a symbolic link is followed (also a dangling one): the file it names is
   * created or replaced, not the link */
  bl_afile_resolve(path, a->path, sizeof a->path);
  int fd = open_tmp(a->path, a->tmp, sizeof a->tmp);
  if (fd < 0) return bl_error_set(err, BL_EIO, "cannot write '%s': %s", path, strerror(errno));
  if (stat(a->path, &st) == 0) (void)fchmod(fd, st.st_mode & 07777); /* keep an existing file's mode */
  a->f = fdopen(fd, "w");
  if (!a->f) {
    int e = errno;
    close(fd);
    unlink(a->tmp);
    return bl_error_set(err, BL_EIO, "cannot write '%s': %s", path, strerror(e));
  }
  return 0;
}

int bl_afile_commit(bl_afile *a, bl_error *err) {
  if (!a->f) return bl_error_set(err, BL_EIO, "cannot write '%s': not open", a->path);
  if (a->is_stdout) {
    int bad = ferror(a->f), e = bad ? EIO : 0;
    if (fflush(a->f) != 0) { bad = 1; e = errno; }
    a->f = NULL;
    return bad ? bl_error_set(err, BL_EIO, "cannot write to standard output: %s", strerror(e)) : 0;
  }
  int bad = ferror(a->f);
  int e = bad ? EIO : 0;
  if (fflush(a->f) != 0) { bad = 1; e = errno; }
  if (fclose(a->f) != 0 && !bad) { bad = 1; e = errno; }
  a->f = NULL;
  if (!bad && a->tmp[0] && rename(a->tmp, a->path) != 0) { bad = 1; e = errno; }
  if (bad) {
    if (a->tmp[0]) unlink(a->tmp);
    return bl_error_set(err, BL_EIO, "cannot write '%s': %s", a->path, strerror(e));
  }
  return 0;
}

void bl_afile_abort(bl_afile *a) {
  if (a->is_stdout) {
    if (a->f) fflush(a->f);
    a->f = NULL;
    return;
  }
  if (a->f) fclose(a->f);
  a->f = NULL;
  if (a->tmp[0]) unlink(a->tmp);
}

int bl_check_writable(const char *path, bl_error *err) {
  int rc = check_target(path, err);
  if (rc) return rc;
  if (bl_afile_is_stdout(path)) return 0;
  char real[PATH_MAX];
  struct stat st;
  if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) return 0; /* a device or FIFO: written in place */
  bl_afile_resolve(path, real, sizeof real);
  path = real;
  char tmp[4096];
  int fd = open_tmp(path, tmp, sizeof tmp);
  if (fd < 0) return bl_error_set(err, BL_EIO, "cannot write '%s': %s", path, strerror(errno));
  close(fd);
  unlink(tmp);
  return 0;
}

/* The output rule for a file made by another program (gnuplot's PNG): tmp
 * is complete; put it at path as bl_afile_commit would: through a symbolic
 * link to the file it names, into a device or FIFO in place (copied, tmp
 * removed), else renamed over the regular file, keeping its mode. */
int bl_afile_install(const char *tmp, const char *path, bl_error *err) {
  char target[PATH_MAX];
  struct stat st;
  int rc = 0, std = bl_afile_is_stdout(path);
  if (std || (stat(path, &st) == 0 && !S_ISREG(st.st_mode))) {
    if (std) fflush(stdout);
    int in = open(tmp, O_RDONLY | O_CLOEXEC), out = std ? dup(1) : open(path, O_WRONLY | O_CLOEXEC);
    char buf[65536];
    ssize_t k = 0;
    while (in >= 0 && out >= 0 && (k = read(in, buf, sizeof buf)) > 0)
      for (ssize_t off = 0; off < k;) {
        ssize_t w = write(out, buf + off, (size_t)(k - off));
        if (w <= 0) { k = -1; break; }
        off += w;
      }
    int e = errno;
    if (in < 0 || out < 0 || k < 0) rc = bl_error_set(err, BL_EIO, "cannot write '%s': %s", path, strerror(e));
    if (in >= 0) close(in);
    if (out >= 0) close(out);
    unlink(tmp);
    return rc;
  }
  bl_afile_resolve(path, target, sizeof target);
  if (stat(target, &st) == 0) (void)chmod(tmp, st.st_mode & 07777);
  if (rename(tmp, target) != 0) {
    rc = bl_error_set(err, BL_EIO, "cannot write '%s': %s", path, strerror(errno));
    unlink(tmp);
  }
  return rc;
}
