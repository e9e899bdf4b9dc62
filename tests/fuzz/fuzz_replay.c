/* fuzz_replay.c - a deterministic fuzz run without libFuzzer, for ctest in
 * every build (gcc, ASan/UBSan): each corpus file is fed to its target as
 * is and then as N mutants from a fixed-seed generator (bit flips, byte
 * insertions and deletions, truncation, splices of other corpus files, runs
 * of interesting bytes such as '{', NUL, CR, 0xff).  Same corpus, same N,
 * same inputs: a failure found in CI is reproduced by the same command.
 *
 *   fuzz_replay [-n N] model DIR_OR_FILE... [csv DIR_OR_FILE...] [plugin DIR_OR_FILE...]
 */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "fuzz_targets.h"

typedef struct input {
  char *path;
  uint8_t *data;
  size_t size;
  int csv;
} input;

static input *inputs;
static int ninputs, capinputs;

static void add_file(const char *path, int csv) {
  FILE *f = fopen(path, "rb");
  if (!f) return;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  if (n < 0 || n > (1 << 20)) {
    fclose(f);
    return;
  }
  uint8_t *d = malloc((size_t)n + 1);
  if (!d || fread(d, 1, (size_t)n, f) != (size_t)n) {
    free(d);
    fclose(f);
    return;
  }
  fclose(f);
  if (ninputs == capinputs) {
    capinputs = capinputs ? 2 * capinputs : 64;
    inputs = realloc(inputs, (size_t)capinputs * sizeof *inputs);
    if (!inputs) exit(2);
  }
  inputs[ninputs++] = (input){strdup(path), d, (size_t)n, csv};
}

static int cmp_name(const void *a, const void *b) {
  return strcmp(*(char *const *)a, *(char *const *)b);
}

static void add_path(const char *path, int csv) {
  struct stat st;
  if (stat(path, &st) != 0) {
    fprintf(stderr, "fuzz_replay: cannot read %s\n", path);
    exit(2);
  }
  if (!S_ISDIR(st.st_mode)) {
    add_file(path, csv);
    return;
  }
  DIR *d = opendir(path);
  if (!d) return;
  char *names[4096];
  int n = 0;
  struct dirent *e;
  while ((e = readdir(d)) && n < 4096)
    if (e->d_name[0] != '.') names[n++] = strdup(e->d_name);
  closedir(d);
  qsort(names, (size_t)n, sizeof *names, cmp_name); /* deterministic order */
  for (int i = 0; i < n; i++) {
    char p[4096];
    snprintf(p, sizeof p, "%s/%s", path, names[i]);
    add_file(p, csv);
    free(names[i]);
  }
}

static uint64_t rng_state;
static uint32_t rnd(void) { /* splitmix64 */
  uint64_t z = (rng_state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return (uint32_t)((z ^ (z >> 31)) >> 32);
}

static size_t mutate(const input *in, uint8_t *out, size_t cap) {
  static const uint8_t special[] = {'{', '}', '[', ']', '=', ',', '"', '\\', '\n', '\r', 0, 0xff,
                                    0xef, '-', '.', 'e', '9', '#', ';', '\t', '(', ')'};
  size_t n = in->size < cap ? in->size : cap;
  memcpy(out, in->data, n);
  int k = 1 + (int)(rnd() % 4);
  for (int j = 0; j < k; j++) {
    uint32_t op = rnd() % 7, pos = n ? rnd() % (uint32_t)n : 0;
    switch (op) {
      case 0: if (n) out[pos] ^= (uint8_t)(1u << (rnd() % 8)); break;             /* bit flip */
      case 1: if (n) out[pos] = special[rnd() % sizeof special]; break;           /* special byte */
      case 2: if (n < cap) { memmove(out + pos + 1, out + pos, n - pos); out[pos] = special[rnd() % sizeof special]; n++; } break;
      case 3: if (n) { memmove(out + pos, out + pos + 1, n - pos - 1); n--; } break; /* delete */
      case 4: n = pos; break;                                                      /* truncate */
      case 5: { /* repeat a byte many times (deep nesting, long numbers) */
        uint32_t rep = 1 + rnd() % 200;
        uint8_t c = special[rnd() % sizeof special];
        if (n + rep <= cap) { memmove(out + pos + rep, out + pos, n - pos); memset(out + pos, c, rep); n += rep; }
        break;
      }
      default: { /* splice a piece of another input of the same kind */
        const input *o = &inputs[rnd() % (uint32_t)ninputs];
        if (o->size && o->csv == in->csv) {
          size_t from = rnd() % o->size, len = 1 + rnd() % 64;
          if (from + len > o->size) len = o->size - from;
          if (n + len <= cap) { memmove(out + pos + len, out + pos, n - pos); memcpy(out + pos, o->data + from, len); n += len; }
        }
        break;
      }
    }
  }
  return n;
}

int main(int argc, char **argv) {
  int nmut = 50, csv = 0;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "-n") && i + 1 < argc) nmut = atoi(argv[++i]);
    else if (!strcmp(argv[i], "model")) csv = 0;
    else if (!strcmp(argv[i], "csv")) csv = 1;
    else if (!strcmp(argv[i], "plugin")) csv = 2; /* (the field is the input's kind) */
    else add_path(argv[i], csv);
  }
  if (ninputs == 0) {
    fprintf(stderr, "usage: fuzz_replay [-n N] model DIR... [csv DIR...] [plugin DIR...]\n");
    return 2;
  }
  size_t cap = 1 << 16;
  uint8_t *buf = malloc(cap + 1);
  long runs = 0;
  for (int i = 0; i < ninputs; i++) {
    const input *in = &inputs[i];
    int (*target)(const uint8_t *, size_t) =
        in->csv == 2 ? fuzz_plugin_file : in->csv ? fuzz_irregularity_csv : fuzz_model_file;
    target(in->data, in->size);
    runs++;
    rng_state = 0x5EEDull + (uint64_t)i * 1000003ull; /* per input: adding inputs keeps the others' mutants */
    for (int m = 0; m < nmut; m++) {
      size_t n = mutate(in, buf, cap);
      target(buf, n);
      runs++;
    }
  }
  printf("fuzz_replay: %d corpus inputs, %ld runs, no crash\n", ninputs, runs);
  free(buf);
  return 0;
}
