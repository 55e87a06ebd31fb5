/* Mutant files of rheo-pipeline: the mutant's name, its single-ring table and optional measured
   double rings ([mutant]), and how to simulate it ([simulation]). The format is in
   rheo-pipeline(1). */
#ifndef LR_MUTANTFILE_H
#define LR_MUTANTFILE_H

#include "base/error.h"

typedef struct {
  char path[4096];
  char name[64];          /* letters, digits, '_', '-', '.' */
  char single_ring[4096]; /* relative paths are made relative to the mutant file */
  char double_ring[4096]; /* "" when not given */
  char base[4096];        /* the parameter set the mutant differs from; "": the built-in defaults */
  int replicates;         /* default 16 */
  double t_end_h;         /* default 48 */
  unsigned long seed;     /* default 1 */
} lr_mutant;

/* Reads and checks path; errors are "FILE:LINE: key 'K': ..." (an unknown key or section, a bad
   value, a missing name or single_ring). Does not open the files it names. */
int lr_mutant_read(const char *path, lr_mutant *m, lr_error *err);

#endif
