/* Parameters of the active wet vertex model (units: um, h; forces in units of the per-cell
   substrate friction xi times um/h). data/params/default.ini documents each one. */
#ifndef LR_PARAMS_H
#define LR_PARAMS_H

#include "base/error.h"
#include "mesh/pattern.h"

#include <stddef.h>

typedef struct {
  /* pattern */
  lr_geometry geometry;
  double r_in_um, r_out_um;       /* single, double and innermost concentric ring; disk: r_out */
  double center_distance_um;      /* double ring: distance between the centres */
  double neck_fillet_um;          /* double ring: rounding of the notches between the rings */
  int double_tissues;             /* double ring: 1 tissue over both rings, or 2 (one per ring) */
  int n_rings;                    /* concentric: number of rings */
  double ring_gap_um;             /* concentric: gap between successive rings */
  /* cells */
  double cell_area_um2;           /* preferred area A0 (mean) */
  double area_noise;              /* relative sd of A0 between cells (paper: 5%) */
  double packing;                 /* sum of A0 over the pattern's area: > 1 keeps it filled */
  double shape_index;             /* p0 = P0 / sqrt(A0) */
  double k_area;                  /* K_A, xi/(um^2 h) */
  double k_perimeter;             /* K_P, xi/h */
  double edge_tension;            /* line tension on tissue-edge edges, xi um/h */
  double k_confine;               /* confinement stiffness, xi/h */
  double k_spread;                /* pull of tissue-edge vertices inside the pattern to its edge, xi/h */
  double contact_range_um;        /* self-avoidance range of the tissue edge */
  double k_contact_per_h;         /* self-avoidance stiffness, xi/h */
  double k_outline_per_h;         /* self-avoidance of each cell's outline, xi/h */
  double k_short_edge;            /* push-back of edges shorter than half t1_length_um, xi/h */
  /* activity */
  double v_a_um_per_h;            /* free speed v_a = F_a / xi */
  double mu_a_per_h;              /* polarity alignment rate */
  double noise_rot_per_h;         /* rotational diffusion D_r of the polarity, rad^2/h */
  int polarity_tangential;        /* 1: start with polarities along each ring's ccw tangent */
  /* dissipation */
  double xi;                      /* substrate friction per cell (the unit of force / speed) */
  double eta;                     /* junctional viscosity, xi (Fu et al. 2024); 0 = dry */
  double eta_cell;                /* cell viscosity, xi (dissipation eta_cell A |sym grad v|^2 a cell) */
  double cg_tol;                  /* relative residual of the wet solve */
  /* topology */
  double t1_length_um;            /* edges shorter than this are flipped */
  double t1_new_factor;           /* new edge length / t1 length */
  double t1_cooldown_h;           /* an edge born in a T1 cannot flip back before this age */
  /* time */
  double t_relax_h;               /* passive relaxation before t = 0 (not recorded) */
  double t_end_h, dt_h, t_out_h;
  int semi_implicit;              /* 1: the stiff elastic terms enter the velocity solve (model/implicit) */
  double max_move_um;             /* cap of a vertex move per step */
} lr_params;

/* The defaults (the values of data/params/default.ini). */
void lr_params_default(lr_params *p);

/* Builds the pattern the parameters describe. */
void lr_params_pattern(const lr_params *p, lr_pattern *out);


/* The parameter table: one entry per INI key. */
typedef enum { LR_KEY_REAL, LR_KEY_INT, LR_KEY_GEOMETRY } lr_key_type;

typedef struct {
  const char *name;   /* INI key, unit in the name */
  lr_key_type type;
  size_t offset;      /* into lr_params */
  double def;         /* default (geometry: enum value) */
  double min, max;    /* allowed closed range */
  int min_open;       /* 1: the minimum itself is not allowed */
  const char *doc;
} lr_param_key;

extern const lr_param_key lr_param_keys[];
extern const int lr_param_nkeys;

/* Finds a key; NULL when unknown. */
const lr_param_key *lr_params_find(const char *name);

/* The key nearest to an unknown name (edit distance at most a third of its length, at least
   2), for a "did you mean" hint; NULL when none is that near. */
const char *lr_params_nearest(const char *name);

/* Checks relations between keys (r_in < r_out, t_out >= dt, ...); message in err. */
int lr_params_check(const lr_params *p, lr_error *err);

/* A combination of keys that is valid but almost surely not meant: 1 and the reason in buf,
   else 0. */
int lr_params_advice(const lr_params *p, char *buf, size_t len);

#endif
