/* png_check.c - is a file a complete PNG?  gnuplot exits 0 when its write
 * fails (a full disk, a file size limit), leaving a truncated image; only a
 * file with the PNG signature at its start and the IEND chunk at its end is
 * put in place.  PNG: ISO/IEC 15948:2004 (W3C PNG second
 * edition), 5.2 signature, 11.2.5 IEND: length 0, type "IEND", CRC AE 42 60 82. */
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "png_check.h"

static const unsigned char PNG_SIG[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
static const unsigned char PNG_IEND[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};

static int read_at(int fd, off_t off, unsigned char *buf, size_t n) {
  size_t got = 0;
  while (got < n) {
    ssize_t k = pread(fd, buf + got, n - got, off + (off_t)got);
    if (k <= 0) return -1;
    got += (size_t)k;
  }
  return 0;
}

int bl_png_complete(const char *path) {
  int fd = open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  struct stat st;
  unsigned char head[8], tail[12];
  int ok = fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size >= 8 + 12 + 25 && /* + IHDR */
           read_at(fd, 0, head, sizeof head) == 0 && read_at(fd, st.st_size - 12, tail, sizeof tail) == 0 &&
           memcmp(head, PNG_SIG, sizeof head) == 0 && memcmp(tail, PNG_IEND, sizeof tail) == 0;
  close(fd);
  return ok;
}
