/* Topological changes of the simulated tissue after a move. */
#ifndef LR_REMODEL_H
#define LR_REMODEL_H

#include "model/sim.h"

/* Flips every edge shorter than the T1 length (three new-edge lengths where the fold guard held
   a vertex; a young edge only once it has collapsed), at most one change per cell per step; a
   T1 that would split the tissue cuts the junction instead; one that would open the exterior
   deep inside the pattern (a wound) is refused unless its edge has collapsed; without a T1,
   parts of the tissue edge that meet zip (a notch whose sides touch at its mouth joins
   instead); small three-edge holes close. Updates the edge
   lists and the friction weights, logs the events (after t = 0), marks stale the wet solve's
   blocks (any change) and the contact and confinement lists (a change of the tissue edge), and
   voids the changed cells' fold-guard margins. `moved` bounds how far any vertex moved
   since the last force evaluation (whose edge lengths rule out the long edges). LR_ENOMEM
   when out of memory. */
int lr_remodel(lr_sim *s, double moved);

#endif
