/* Ensembles compared with a reference ensemble (e.g. WT against ShIIA and ShIIB): for each other
   group, velocity, tau, R^2 and elongation over the stable runs (Welch's t-test) and the ODR
   share among them (Fisher's exact test), mutant against reference, p adjusted by Holm's method
   over the table; with the paper's single-ring fits of the groups' names beside them. */
#ifndef LR_GROUPS_H
#define LR_GROUPS_H

#include "base/error.h"

#define LR_GROUPS_MAX 8

typedef struct {
  const char *name;     /* as in the table, e.g. "WT" */
  const char *sweepdir; /* a rheo-sweep output directory (summary.tsv) */
} lr_group_source;

/* Writes OUT/groups.tsv (the comparison columns of rheo-pipeline's comparison.tsv) and
   OUT/groups.tex (a standalone LaTeX document: each group's mean +- sd (n) per quantity, the
   Holm-adjusted p against the first group, and the paper's fits from fits (NULL: none; rows
   whose condition is a group's name)). g[0] is the reference. */
int lr_groups_write(const lr_group_source *g, int ng, const char *fits, const char *out, lr_error *err);

#endif
