/* tui_keywatch.c - a thread that watches the terminal for Esc and Ctrl-C
 * while the main thread is blocked (tui_keywatch.h). */
#include "tui_keywatch.h"

#include <poll.h>
#include <unistd.h>

#define KW_ESC 27
#define KW_CTRL_C 3

static void *watch(void *arg) {
  tui_keywatch *k = arg;
  while (!k->stop && !k->cancel) {
    struct pollfd pf = {k->fd, POLLIN, 0};
    if (poll(&pf, 1, 50) <= 0) continue;
    unsigned char c;
    ssize_t n = read(k->fd, &c, 1);
    if (n <= 0) break; /* the terminal went away */
    if (c == KW_ESC || c == KW_CTRL_C) k->cancel = 1;
  }
  return NULL;
}

void tui_keywatch_start(tui_keywatch *k, int fd) {
  k->fd = fd, k->cancel = 0, k->stop = 0, k->running = 0;
  if (fd < 0 || !isatty(fd)) return;
  k->running = pthread_create(&k->th, NULL, watch, k) == 0;
}

void tui_keywatch_stop(tui_keywatch *k) {
  if (!k->running) return;
  k->stop = 1;
  pthread_join(k->th, NULL);
  k->running = 0;
}
