/* Single-ring assays of simulated sets (the paper's Fig. 3C, 4B): the rings of concentric runs
   (rheo-sweep outputs of geometry = concentric), their speed against rms radius, the V1 law
   fitted per set with its 80% band, beside the activity the set was given. */
#ifndef LR_RINGS_H
#define LR_RINGS_H

#include "report/groups.h"

/* Writes OUT/rings-fit.tsv (group param estimate se ci_low ci_high level method input: the
   fit of every steadily rotating ring of every finished run, and the set's own v_a or mu_a),
   OUT/v1-bands.dat and OUT/v1-bands.gp. */
int lr_rings_write(const lr_group_source *g, int ng, const char *out, lr_error *err);

#endif
