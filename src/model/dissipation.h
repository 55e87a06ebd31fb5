/* Vertex velocities from forces. Dry: xi_i v_i = F_i. Wet (Fu et al. 2024, the paper's
   "wet vertex model"): xi_i v_i - eta sum_j t_ij (t_ij . (v_j - v_i)) = F_i over the edges
   (i, j), t_ij their unit vectors: a sparse symmetric positive definite 2N x 2N system, solved
   by conjugate gradients with a 2x2 block-Jacobi preconditioner from the caller's guess (the
   simulation extrapolates its last two solutions: the matrix changes little between steps),
   mended locally first where it is far off. An optional cell viscosity eta_c (after the bulk
   viscosity of Lin, Tlili & Rupprecht 2026) adds the dissipation eta_c A_J |sym grad v|^2 of
   each cell's mean velocity gradient, grad v = (1/A_J) sum_k v_k (x) c_k with
   c_k = 1/2 R(x_{k+1} - x_{k-1}), R(a, b) = (b, -a) (the divergence theorem, exact for affine
   flows): it damps the shear of a cell that the edges' dashpots, acting along the edges only,
   leave free, and like them it ignores rigid translations and rotations. */
#ifndef LR_DISSIPATION_H
#define LR_DISSIPATION_H

#include "mesh/mesh.h"

/* Low-rank terms added to the solve's matrix (the stiffness that the linearly implicit step
   takes in, model/implicit): term k is kappa_k1 (g_k1 . v) g_k1 + kappa_k2 (g_k2 . v) g_k2, two
   rank-1 parts over the same vertices (a cell's area and perimeter share its vertices; a term
   with one part has kappa_k2 = 0), with the entries start[k] .. start[k + 1] - 1, each a vertex
   and its g_k1, g_k2 (4 doubles). And, unless n_edges is 0, one across each edge of the mesh:
   edge_k[e] (n_e . (v_a - v_b)) n_e at a (its negative at b), n_e the edge's unit normal (the
   wet solve adds these with its edge dashpots, which act along the edges). And n_sites terms of
   one vertex each, kappa (g . v_i) g at vertex site[i], kept as the block kappa g g^T. */
typedef struct {
  int n, cap_terms, cap_entries;
  int *start, *vertex; /* n + 1 term starts; start[n] entries' vertices */
  double *kappa, *g;   /* 2 coefficients a term; 4 doubles an entry */
  int n_edges, cap_edges;
  double *edge_k;      /* n_edges: 0, or the mesh's ne */
  int n_sites, cap_sites;
  int *site;           /* n_sites vertices */
  double *site_k;      /* 3 a site: the block's xx, xy, yy */
} lr_rank1;

void lr_rank1_free(lr_rank1 *h);
void lr_rank1_clear(lr_rank1 *h);

/* Opens a term of coefficients kappa1, kappa2 with room for up to n entries; LR_ENOMEM when it
   cannot. */
int lr_rank1_open(lr_rank1 *h, double kappa1, double kappa2, int n);

/* Adds an entry (vertex v, g1, g2) to the open term. */
static inline void lr_rank1_add(lr_rank1 *h, int v, double g1x, double g1y, double g2x, double g2y)
{
  int e = h->start[h->n + 1]++;
  double *g = h->g + 4 * e;
  h->vertex[e] = v, g[0] = g1x, g[1] = g1y, g[2] = g2x, g[3] = g2y;
}

/* Closes the open term. */
static inline void lr_rank1_close(lr_rank1 *h) { h->n++; }

/* Adds the one-vertex term kappa g g^T at vertex v; LR_ENOMEM when it cannot. */
int lr_rank1_site(lr_rank1 *h, int v, double kappa, double gx, double gy);

/* Whether h holds no term of any kind (then a solve with it is one without it). */
static inline int lr_rank1_empty(const lr_rank1 *h) { return h->n == 0 && h->n_edges == 0 && h->n_sites == 0; }

/* q += the terms (without those across the edges) times x; returns x . that. */
double lr_rank1_apply(const lr_rank1 *h, const double *x, double *q);

#define LR_WET_REFRESH 8 /* solves between preconditioner updates */
#define LR_WET_RELAX 0.25 /* relaxed locally first: vertices whose |r_i|^2 exceeds this times
                             the goal's, at most 2 nv relaxations a solve */

typedef struct {
  int cap_v;
  int stale;              /* set by the caller when the mesh's topology changed: new blocks */
  int age;                /* solves since the blocks were computed */
  double *r, *z, *p, *q;  /* 2 nv CG work vectors */
  double *pinv;           /* 3 nv inverted preconditioner blocks (xx, xy, yy) */
  int *vedge, *queue;     /* 6 nv: each vertex's edges, their far ends; 2 nv + 1 relaxation queue, flags */
  int cap_c;
  double *cw, *carea;     /* 2 LR_MESH_MAXV nc cell-gradient weights c_k, nc areas, of this solve */
  int no_relax;           /* a vertex with more than three edges: no local relaxation */
  long relaxed;           /* local relaxations of the last solve */
  int iterations;         /* of the last solve */
  double residual;        /* relative residual |F - A v| / |F| of the last solve */
} lr_wet_solver;

void lr_wet_solver_free(lr_wet_solver *s);

/* Dry: v_i = F_i / (xi w_i). */
void lr_dissipation_velocity_dry(const lr_mesh *m, const double *w, double xi, const double *f, double *v);

/* Wet: solves A v = f with A = diag(xi w_i) + eta L_t + eta_c L_cells (+ the terms of h unless
   h is NULL) to relative residual tol, t (2 ne) the unit vectors of the edges m->e (as
   lr_forces_compute leaves them), v holding the initial guess on entry. Where the guess's
   residual is large at a few vertices (after a topological change), block Gauss-Seidel relaxes
   them locally before CG (with the edges' couplings only: not with a cell viscosity or rank-1
   terms). The block-Jacobi preconditioner is kept for LR_WET_REFRESH solves (s->stale forces a
   new one, and a new vertex-edge incidence; set it after a topological change).
   Returns 0, LR_ENOMEM, or LR_ENUM when CG does not converge in 10 nv iterations. */
int lr_dissipation_velocity_wet(lr_wet_solver *s, const lr_mesh *m, const double *t, const double *w, double xi,
                                double eta, double eta_c, const lr_rank1 *h, const double *f, double tol, double *v);

/* u . A u for the wet solve's A without a cell viscosity: diag(xi w_i) + eta L_t + the terms of h
   (NULL: none); t the edges' unit vectors, scratch 2 nv doubles (overwritten). */
double lr_dissipation_quadratic(const lr_mesh *m, const double *t, const double *w, double xi, double eta,
                                const lr_rank1 *h, const double *u, double *scratch);

/* The viscous force on each vertex, eta sum_j t_ij (t_ij . (v_j - v_i)) (for tests). */
void lr_dissipation_viscous_force(const lr_mesh *m, double eta, const double *v, double *out);

/* The cell viscosity's force on each vertex, -eta_c sum_J S_J c_k (S_J = sym grad v of cell J,
   c_k its weight at the vertex), in out, and the dissipation rate sum_J eta_c A_J |S_J|^2 in
   *rate. LR_ENOMEM when out of memory. */
int lr_dissipation_cell_force(const lr_mesh *m, double eta_c, const double *v, double *out, double *rate);

#endif
