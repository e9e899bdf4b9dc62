/* tui_keywatch.h - Esc and Ctrl-C while the workbench waits for something
 * outside the event loop (a gnuplot PNG render): a thread reads the
 * terminal and sets a flag that bl_plot_set_cancel watches, so that a slow
 * render is killed at once and the old file is kept. */
#ifndef BALLAST_TUI_KEYWATCH_H
#define BALLAST_TUI_KEYWATCH_H

#include <pthread.h>

typedef struct tui_keywatch {
  pthread_t th;
  int fd, running;
  volatile int cancel; /* set on Esc or Ctrl-C (raw mode: both arrive as bytes) */
  volatile int stop;   /* asks the thread to leave */
} tui_keywatch;

/* Start watching fd (a terminal; nothing is started otherwise, and cancel
 * stays 0).  The keys read meanwhile are consumed: a render takes the
 * keyboard, as a modal dialog would. */
void tui_keywatch_start(tui_keywatch *k, int fd);
void tui_keywatch_stop(tui_keywatch *k);

#endif
