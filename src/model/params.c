/* The model's parameters: names, units, defaults and allowed ranges. */
#include "model/params.h"

#include <math.h>
#include <stdio.h>
#include <stddef.h>
#include <string.h>

#define R(field) LR_KEY_REAL, offsetof(lr_params, field)
#define I(field) LR_KEY_INT, offsetof(lr_params, field)

/* Defaults and why (see data/params/default.ini and wt.ini): the WT set. Bands 30 um wide
   (R_in 70, R_out 100) holding cells of 300 um^2, 1-2 across, as large as the paper's M0 =
   (32.5 um)^2 implies: the dry tau is the cells' length over the rings' speed, so only such cells
   reach the paper's; WT activity from the Fig. 4 single-ring fit (v_a 39.2 um/h, mu_a 0.5 1/h);
   tangent rings with a neck rounded by 10 um, p0 4.28, K_P = 20 xi/h and eta = 0.47 xi from a
   calibration (wt.ini says how); the step 0.005 h, linearly implicit in the stiff elastic terms
   (semi_implicit). */
const lr_param_key lr_param_keys[] = {
    {"geometry", LR_KEY_GEOMETRY, offsetof(lr_params, geometry), LR_GEOM_DOUBLE, 0, 3, 0,
     "single | concentric | double | disk"},
    {"r_in_um", R(r_in_um), 70, 0, 1e5, 0, "inner radius of the (innermost) ring"},
    {"r_out_um", R(r_out_um), 100, 0, 1e5, 1, "outer radius of the (innermost) ring; disk radius"},
    {"center_distance_um", R(center_distance_um), 200, 0, 1e6, 1,
     "double ring: distance between the centres (experiments 203; at 200 the bands touch, below it they "
     "overlap)"},
    {"neck_fillet_um", R(neck_fillet_um), 10, 0, 1e4, 0,
     "double ring: smooth-min radius rounding the notches where the rings' outer edges cross"},
    {"double_tissues", I(double_tissues), 1, 1, 2, 0,
     "double ring: 1, one tissue over both rings (the neck shared); 2, one per ring, touching at the contact "
     "without adhering, on bands that do not overlap (experimental; reports/README.md)"},
    {"n_rings", I(n_rings), 2, 1, LR_MAXRINGS, 0, "concentric: number of non-interacting rings"},
    {"ring_gap_um", R(ring_gap_um), 40, 0, 1e5, 1, "concentric: gap between successive rings"},
    {"cell_area_um2", R(cell_area_um2), 300, 0, 1e6, 1, "mean preferred cell area A0"},
    {"area_noise_rel", R(area_noise), 0.05, 0, 0.5, 0, "relative sd of A0 between cells (paper: 5%)"},
    {"packing", R(packing), 1.1, 0.5, 2, 0,
     "sum of preferred areas over the pattern area: > 1 presses the tissue against the edges, so no gap "
     "opens"},
    {"shape_index", R(shape_index), 4.28, 0, 20, 1, "preferred shape index p0 = P0 / sqrt(A0)"},
    {"k_area_per_um2_h", R(k_area), 0.5, 0, 1e6, 0, "area stiffness K_A, in xi/(um^2 h)"},
    {"k_perimeter_per_h", R(k_perimeter), 20, 0, 1e6, 0, "perimeter stiffness K_P, in xi/h"},
    {"edge_tension_um_per_h", R(edge_tension), 0, 0, 1e6, 0, "line tension on tissue-edge edges, xi um/h"},
    {"k_confine_per_h", R(k_confine), 100, 0, 1e7, 0, "confinement stiffness outside the pattern, xi/h"},
    {"k_spread_per_h", R(k_spread), 100, 0, 1e7, 0,
     "pull of tissue-edge vertices inside the pattern to its edge (edge cells spread to the border), xi/h"},
    {"contact_range_um", R(contact_range_um), 0.5, 0, 100, 0,
     "tissue-edge vertices closer than this to another edge-edge zip with it, or are pushed off when the zip "
     "is refused; also the reach of each cell's self-avoidance (k_outline_per_h)"},
    {"k_contact_per_h", R(k_contact_per_h), 200, 0, 1e7, 0,
     "self-avoidance stiffness, xi/h (0 also turns off zips)"},
    {"k_outline_per_h", R(k_outline_per_h), 1000, 0, 1e7, 0,
     "each cell's vertices are pushed off its other edges within contact_range_um (E = k/2 (delta - d)^2), "
     "xi/h: a squeezed cell cannot pinch or fold a needle's tip (0: off, the paper's energy)"},
    {"k_short_edge_per_h", R(k_short_edge), 0, 0, 1e7, 0,
     "edges shorter than half t1_length_um are pushed back (E = k/2 (l_min - l)^2), xi/h; 300 keeps an edge "
     "whose T1 is refused from collapsing (0: off, the paper's energy)"},
    {"v_a_um_per_h", R(v_a_um_per_h), 39.2, 0, 1e5, 0, "free migration speed v_a = F_a / xi"},
    {"mu_a_per_h", R(mu_a_per_h), 0.5, 0, 1e4, 0, "polarity-velocity alignment rate mu_a"},
    {"noise_rot_rad2_per_h", R(noise_rot_per_h), 0, 0, 1e4, 0, "rotational diffusion D_r of the polarity"},
    {"polarity_tangential", I(polarity_tangential), 0, 0, 1, 0,
     "1: polarities start along each ring's counter-clockwise tangent (0: random, the paper's)"},
    {"xi", R(xi), 1, 0, 1e6, 1, "substrate friction per cell (unit of force per speed)"},
    {"eta", R(eta), 0.47, 0, 1e6, 0, "junctional viscosity (wet model, Fu et al. 2024); 0 = dry"},
    {"eta_cell", R(eta_cell), 0, 0, 1e8, 0,
     "cell viscosity (xi): each cell dissipates eta_cell A |sym grad v|^2, its mean velocity gradient's "
     "shear and dilation (after Lin, Tlili & Rupprecht 2026; 0: off, the paper's model)"},
    {"cg_tol", R(cg_tol), 1e-4, 0, 1e-2, 1,
     "the velocity solve (wet or implicit) stops at a residual of cg_tol |F|"},
    {"t1_length_um", R(t1_length_um), 0.5, 0, 1e3, 1,
     "edges shorter than this are flipped (T1); below contact_range_um each cell's self-avoidance keeps "
     "edges from reaching it (warned)"},
    {"t1_new_factor", R(t1_new_factor), 1.5, 1, 100, 1,
     "new edge length over t1_length_um (> 1: no flip-flop)"},
    {"t1_cooldown_h", R(t1_cooldown_h), 0.1, 0, 1e3, 0,
     "an edge born in a T1 cannot flip back before this age (no flip-flop)"},
    {"t_relax_h", R(t_relax_h), 1, 0, 1e4, 0, "passive relaxation before t = 0 (not recorded)"},
    {"t_end_h", R(t_end_h), 48, 0, 1e6, 1, "simulated time"},
    {"dt_h", R(dt_h), 0.005, 0, 1, 1, "time step"},
    {"semi_implicit", I(semi_implicit), 1, 0, 1, 0,
     "1: the area, perimeter, edge tension, contact and confinement stiffness enter the solve, (A + dt H) v "
     "= F (linearly implicit Euler): dt may pass explicit Euler's limit (0: explicit)"},
    {"t_out_h", R(t_out_h), 0.1, 0, 1e6, 1, "time between recorded frames"},
    {"max_move_um", R(max_move_um), 0.25, 0, 1e3, 1, "cap of one vertex move per step (half the T1 length)"},
};
const int lr_param_nkeys = sizeof lr_param_keys / sizeof lr_param_keys[0];

const lr_param_key *lr_params_find(const char *name)
{
  for (int k = 0; k < lr_param_nkeys; k++)
    if (strcmp(lr_param_keys[k].name, name) == 0)
      return &lr_param_keys[k];
  return NULL;
}

void lr_params_default(lr_params *p)
{
  memset(p, 0, sizeof *p);
  for (int k = 0; k < lr_param_nkeys; k++) {
    const lr_param_key *key = &lr_param_keys[k];
    char *base = (char *)p + key->offset;
    if (key->type == LR_KEY_REAL)
      *(double *)base = key->def;
    else if (key->type == LR_KEY_INT)
      *(int *)base = (int)key->def;
    else
      *(lr_geometry *)base = (lr_geometry)key->def;
  }
}

int lr_params_check(const lr_params *p, lr_error *err)
{
  if (p->geometry != LR_GEOM_DISK && !(p->r_in_um < p->r_out_um))
    return lr_error_set(err, LR_EINVAL, "r_in_um = %g must be smaller than r_out_um = %g", p->r_in_um,
                        p->r_out_um);
  if (p->geometry == LR_GEOM_DOUBLE && !(p->center_distance_um > p->r_out_um))
    return lr_error_set(err, LR_EINVAL, "center_distance_um = %g must exceed r_out_um = %g",
                        p->center_distance_um, p->r_out_um);
  if (p->geometry == LR_GEOM_DOUBLE && !(p->center_distance_um <= 2 * p->r_out_um + 1e-9))
    return lr_error_set(err, LR_EINVAL,
                        "center_distance_um = %g leaves the rings apart (> 2 r_out_um = %g): the tissues must touch",
                        p->center_distance_um, 2 * p->r_out_um);
  /* Two tissues that do not adhere cannot share an overlap: both are confined to it, and the
     contact alone does not keep their cells apart. */
  if (p->geometry == LR_GEOM_DOUBLE && p->double_tissues == 2 && p->center_distance_um < 2 * p->r_out_um - 1e-9)
    return lr_error_set(err, LR_EINVAL,
                        "double_tissues = 2 needs bands that touch without overlapping: center_distance_um = %g is "
                        "below 2 r_out_um = %g",
                        p->center_distance_um, 2 * p->r_out_um);
  if (!(p->t_out_h >= p->dt_h))
    return lr_error_set(err, LR_EINVAL, "t_out_h = %g is shorter than dt_h = %g", p->t_out_h, p->dt_h);
  if (!(p->dt_h <= p->t_end_h))
    return lr_error_set(err, LR_EINVAL, "dt_h = %g is longer than t_end_h = %g", p->dt_h, p->t_end_h);
  if (!(p->k_area > 0 || p->k_perimeter > 0))
    return lr_error_set(err, LR_EINVAL, "k_area_per_um2_h and k_perimeter_per_h cannot both be 0");
  double area = p->geometry == LR_GEOM_DISK
                    ? M_PI * p->r_out_um * p->r_out_um
                    : M_PI * (p->r_out_um * p->r_out_um - p->r_in_um * p->r_in_um);
  if (!(p->cell_area_um2 * 3 <= area))
    return lr_error_set(err, LR_EINVAL, "cell_area_um2 = %g leaves fewer than 3 cells in a pattern of %g um^2",
                        p->cell_area_um2, area);
  return LR_OK;
}

int lr_params_advice(const lr_params *p, char *buf, size_t len)
{
  /* an edge shorter than the range puts each end within it of the next edge of its cell */
  if (p->k_outline_per_h > 0 && p->t1_length_um < p->contact_range_um) {
    snprintf(buf, len, "t1_length_um = %g is below contact_range_um = %g: each cell's self-avoidance "
                       "(k_outline_per_h = %g) pushes apart the ends of every edge shorter than the range, "
                       "so edges seldom reach the T1 length and the tissue can jam",
             p->t1_length_um, p->contact_range_um, p->k_outline_per_h);
    return 1;
  }
  return 0;
}

void lr_params_pattern(const lr_params *p, lr_pattern *out)
{
  memset(out, 0, sizeof *out);
  out->kind = p->geometry;
  switch (p->geometry) {
  case LR_GEOM_SINGLE:
    out->nrings = 1;
    out->ring[0] = (lr_ring){0, 0, p->r_in_um, p->r_out_um};
    break;
  case LR_GEOM_DISK:
    out->nrings = 1;
    out->ring[0] = (lr_ring){0, 0, 0, p->r_out_um};
    break;
  case LR_GEOM_DOUBLE:
    out->nrings = 2;
    out->ring[0] = (lr_ring){-p->center_distance_um / 2, 0, p->r_in_um, p->r_out_um};
    out->ring[1] = (lr_ring){p->center_distance_um / 2, 0, p->r_in_um, p->r_out_um};
    out->fillet = p->neck_fillet_um;
    out->apart = p->double_tissues == 2;
    break;
  case LR_GEOM_CONCENTRIC: {
    out->nrings = p->n_rings;
    double w = p->r_out_um - p->r_in_um, r = p->r_in_um;
    for (int k = 0; k < p->n_rings; k++) {
      out->ring[k] = (lr_ring){0, 0, r, r + w};
      r += w + p->ring_gap_um;
    }
    break;
  }
  }
}

/* Levenshtein distance of a and b (each under 64 characters; longer ones count as far). */
static int edit_distance(const char *a, const char *b)
{
  size_t n = strlen(a), m = strlen(b);
  if (n >= 64 || m >= 64)
    return 1 << 20;
  int row[65];
  for (size_t j = 0; j <= m; j++)
    row[j] = (int)j;
  for (size_t i = 1; i <= n; i++) {
    int diag = row[0];
    row[0] = (int)i;
    for (size_t j = 1; j <= m; j++) {
      int up = row[j], best = diag + (a[i - 1] != b[j - 1]);
      best = up + 1 < best ? up + 1 : best;
      best = row[j - 1] + 1 < best ? row[j - 1] + 1 : best;
      diag = up, row[j] = best;
    }
  }
  return row[m];
}

const char *lr_params_nearest(const char *name)
{
  int limit = (int)strlen(name) / 3 > 2 ? (int)strlen(name) / 3 : 2, best = limit + 1;
  const char *found = NULL;
  for (int k = 0; k < lr_param_nkeys; k++) {
    int d = edit_distance(name, lr_param_keys[k].name);
    if (d < best)
      best = d, found = lr_param_keys[k].name;
  }
  return found;
}
