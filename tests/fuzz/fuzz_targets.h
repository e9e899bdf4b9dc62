/* fuzz_targets.h - entry points of the fuzz targets (fuzz_targets.c). */
#ifndef BALLAST_FUZZ_TARGETS_H
#define BALLAST_FUZZ_TARGETS_H
#include <stddef.h>
#include <stdint.h>
int fuzz_model_file(const uint8_t *data, size_t size);
int fuzz_irregularity_csv(const uint8_t *data, size_t size);
int fuzz_plugin_file(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
#endif
