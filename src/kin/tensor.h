/* Symmetric 2x2 tensors for tissue kinematics (Graner et al. 2008): texture, strain,
   rearrangement rate; deviators, products and eigenvalues. */
#ifndef LR_TENSOR_H
#define LR_TENSOR_H

typedef struct {
  double xx, xy, yy;
} lr_sym2;

/* a (x) a for a vector (ax, ay). */
lr_sym2 lr_sym2_outer(double ax, double ay);

lr_sym2 lr_sym2_add(lr_sym2 a, lr_sym2 b);
lr_sym2 lr_sym2_scale(lr_sym2 a, double s);

/* Deviator A - tr(A)/2 I. */
lr_sym2 lr_sym2_dev(lr_sym2 a);

/* (A^-1 B)_sym = (A^-1 B + (A^-1 B)^T) / 2 for symmetric A (invertible) and B; NaNs when A is
   singular. */
lr_sym2 lr_sym2_solve_sym(lr_sym2 a, lr_sym2 b);

/* Eigenvalues, l1 >= l2. */
void lr_sym2_eigen(lr_sym2 a, double *l1, double *l2);

#endif
