/* Tracked cells from experiments: frames, neighbour links and their changes. */
#include "kin/tracks.h"

#include "io/table.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void lr_tracks_free(lr_tracks *t)
{
  free(t->time), free(t->frame), free(t->xy), free(t->v), free(t->nb_ptr), free(t->nb), free(t->link), free(t->link_time);
  memset(t, 0, sizeof *t);
}

typedef struct {
  long id;
  int local;
} id_entry;

static int by_id(const void *a, const void *b)
{
  long x = ((const id_entry *)a)->id, y = ((const id_entry *)b)->id;
  return x < y ? -1 : x > y;
}

static int by_key(const void *a, const void *b)
{
  long long x = *(const long long *)a, y = *(const long long *)b;
  return x < y ? -1 : x > y;
}

/* Local index of cell id in frame f (ids sorted per frame), or -1. */
static int find(const id_entry *ids, const int *start, int f, long id)
{
  int lo = start[f], hi = start[f + 1] - 1;
  while (lo <= hi) {
    int mid = (lo + hi) / 2;
    if (ids[mid].id == id)
      return ids[mid].local;
    if (ids[mid].id < id)
      lo = mid + 1;
    else
      hi = mid - 1;
  }
  return -1;
}

static int integer(const lr_table *t, size_t r, size_t c, long *out, lr_error *err)
{
  double v;
  if (lr_table_number(t, r, c, &v, err))
    return LR_EINVAL;
  if (v != floor(v) || v < 0)
    return lr_error_set(err, LR_EINVAL, "%s:%zu: column '%s': %g is not a non-negative integer",
                        lr_table_name(t), lr_table_line(t, r), lr_table_header(t, c), v);
  *out = (long)v;
  return LR_OK;
}

int lr_tracks_read(const char *cells_path, const char *links_path, double dt_min, double um_per_px,
                   lr_tracks *out, lr_error *err)
{
  memset(out, 0, sizeof *out);
  lr_table *ct = NULL, *lt = NULL;
  int rst = lr_table_read(cells_path, &ct, err);
  if (!rst && (rst = lr_table_read(links_path, &lt, err)))
    lr_table_free(ct);
  if (rst)
    return rst;
  size_t cf, cc, cx, cy, lf, la, lb;
  int st = LR_OK;
  id_entry *ids = NULL;
  int *start = NULL, *fnum = NULL, *cnt = NULL;
  long long *keys = NULL;
  if (lr_table_column(ct, "frame", &cf, err) || lr_table_column(ct, "cell", &cc, err) ||
      lr_table_column(ct, "x", &cx, err) || lr_table_column(ct, "y", &cy, err) ||
      lr_table_column(lt, "frame", &lf, err) || lr_table_column(lt, "cell_a", &la, err) ||
      lr_table_column(lt, "cell_b", &lb, err)) {
    st = LR_EINVAL;
    goto done;
  }
  size_t nc = lr_table_nrows(ct), nl = lr_table_nrows(lt);
  if (nc == 0) {
    st = lr_error_set(err, LR_EINVAL, "%s: no cells", cells_path);
    goto done;
  }
  ids = malloc(nc * sizeof *ids);
  start = malloc((nc + 1) * sizeof *start);
  fnum = malloc((nc + 1) * sizeof *fnum);
  out->xy = malloc(nc * 2 * sizeof *out->xy);
  out->v = malloc(nc * 2 * sizeof *out->v);
  out->time = malloc((nc + 1) * sizeof *out->time);
  if (!ids || !start || !fnum || !out->xy || !out->v || !out->time) {
    st = lr_error_set(err, LR_ENOMEM, "out of memory");
    goto done;
  }
  /* cells: frames in non-decreasing order */
  long prev = -1;
  int nf = 0;
  for (size_t r = 0; r < nc; r++) {
    long fr, id;
    double x, y;
    if ((st = integer(ct, r, cf, &fr, err)) || (st = integer(ct, r, cc, &id, err)) ||
        (st = lr_table_number(ct, r, cx, &x, err)) || (st = lr_table_number(ct, r, cy, &y, err)))
      goto done;
    if (fr < prev) {
      st = lr_error_set(err, LR_EINVAL, "%s:%zu: column 'frame': frame %ld after frame %ld (frames out of order)",
                        cells_path, lr_table_line(ct, r), fr, prev);
      goto done;
    }
    if (fr != prev) {
      start[nf] = (int)r;
      fnum[nf] = (int)fr;
      out->time[nf] = fr * dt_min / 60;
      nf++;
      prev = fr;
    }
    ids[r] = (id_entry){id, (int)r - start[nf - 1]};
    out->xy[2 * r] = x * um_per_px, out->xy[2 * r + 1] = y * um_per_px;
  }
  start[nf] = (int)nc;
  out->nf = nf;
  for (int f = 0; f < nf; f++) {
    qsort(ids + start[f], (size_t)(start[f + 1] - start[f]), sizeof *ids, by_id);
    for (int k = start[f] + 1; k < start[f + 1]; k++)
      if (ids[k].id == ids[k - 1].id) {
        st = lr_error_set(err, LR_EINVAL, "%s: cell %ld is listed twice in frame %d", cells_path, ids[k].id, fnum[f]);
        goto done;
      }
  }
  /* links: pair keys per frame, then neighbour lists */
  keys = malloc((nl + 1) * sizeof *keys);
  cnt = calloc((size_t)nf + 1, sizeof *cnt);
  int *lfr = malloc((nl + 1) * sizeof *lfr);
  if (!keys || !cnt || !lfr) {
    free(lfr);
    st = lr_error_set(err, LR_ENOMEM, "out of memory");
    goto done;
  }
  for (size_t r = 0; r < nl; r++) {
    long fr, a, b;
    if ((st = integer(lt, r, lf, &fr, err)) || (st = integer(lt, r, la, &a, err)) || (st = integer(lt, r, lb, &b, err))) {
      free(lfr);
      goto done;
    }
    int f = 0;
    while (f < nf && fnum[f] != fr)
      f++;
    int ia = f < nf ? find(ids, start, f, a) : -1, ib = f < nf ? find(ids, start, f, b) : -1;
    if (ia < 0 || ib < 0 || a == b) {
      st = lr_error_set(err, LR_EINVAL, "%s:%zu: column '%s': link to %s cell %ld in frame %ld", links_path,
                        lr_table_line(lt, r), ia < 0 ? "cell_a" : "cell_b", a == b ? "the same" : "an unknown",
                        ia < 0 ? a : b, fr);
      free(lfr);
      goto done;
    }
    long lo = a < b ? a : b, hi = a < b ? b : a;
    keys[r] = ((long long)lo << 32) | hi;
    lfr[r] = f;
    cnt[f]++;
  }
  /* sort links by (frame, key) via a stable order: group per frame */
  long long *byf = malloc((nl + 1) * sizeof *byf);
  int *lstart = calloc((size_t)nf + 1, sizeof *lstart);
  if (!byf || !lstart) {
    free(lfr), free(byf), free(lstart);
    st = lr_error_set(err, LR_ENOMEM, "out of memory");
    goto done;
  }
  for (int f = 0; f < nf; f++)
    lstart[f + 1] = lstart[f] + cnt[f];
  memset(cnt, 0, (size_t)nf * sizeof *cnt);
  for (size_t r = 0; r < nl; r++)
    byf[lstart[lfr[r]] + cnt[lfr[r]]++] = keys[r];
  free(lfr);
  for (int f = 0; f < nf; f++) {
    long long *k = byf + lstart[f];
    int n = lstart[f + 1] - lstart[f], m = 0;
    qsort(k, (size_t)n, sizeof *k, by_key);
    for (int i = 0; i < n; i++) /* drop duplicate links */
      if (i == 0 || k[i] != k[i - 1])
        k[m++] = k[i];
    cnt[f] = m;
  }
  out->frame = calloc((size_t)nf, sizeof *out->frame);
  out->nb_ptr = malloc((nc + (size_t)nf) * sizeof *out->nb_ptr);
  out->nb = malloc((2 * nl + 1) * sizeof *out->nb);
  out->link = malloc((2 * nl + 1) * sizeof *out->link);
  out->link_time = malloc((2 * nl + 1) * sizeof *out->link_time);
  int maxn = 0;
  for (int f = 0; f < nf; f++)
    maxn = start[f + 1] - start[f] > maxn ? start[f + 1] - start[f] : maxn;
  int *fill = malloc(((size_t)maxn + 1) * sizeof *fill);
  if (!out->frame || !out->nb_ptr || !out->nb || !out->link || !out->link_time || !fill) {
    free(byf), free(lstart), free(fill);
    st = lr_error_set(err, LR_ENOMEM, "out of memory");
    goto done;
  }
  int nbused = 0;
  for (int f = 0; f < nf; f++) {
    int n = start[f + 1] - start[f];
    int *ptr = out->nb_ptr + start[f] + f;
    for (int c = 0; c <= n; c++)
      ptr[c] = 0;
    for (int i = 0; i < cnt[f]; i++) {
      long long k = byf[lstart[f] + i];
      ptr[find(ids, start, f, (long)(k >> 32)) + 1]++;
      ptr[find(ids, start, f, (long)(k & 0xffffffffLL)) + 1]++;
    }
    for (int c = 0; c < n; c++)
      ptr[c + 1] += ptr[c];
    int *nbf = out->nb + nbused;
    memset(fill, 0, ((size_t)n + 1) * sizeof *fill);
    for (int i = 0; i < cnt[f]; i++) {
      long long k = byf[lstart[f] + i];
      int a = find(ids, start, f, (long)(k >> 32)), b = find(ids, start, f, (long)(k & 0xffffffffLL));
      nbf[ptr[a] + fill[a]++] = b;
      nbf[ptr[b] + fill[b]++] = a;
    }
    out->frame[f] = (lr_kin_frame){n, out->xy + 2 * start[f], ptr, nbf, NULL, NULL, out->v + 2 * start[f], out->time[f]};
    nbused += 2 * cnt[f];
    /* link changes from the previous frame, among cells present in both */
    if (f == 0)
      continue;
    for (int pass = 0; pass < 2; pass++) {
      int g = pass ? f : f - 1, h = pass ? f - 1 : f; /* links of g missing from h */
      const long long *kg = byf + lstart[g], *kh = byf + lstart[h];
      for (int i = 0; i < cnt[g]; i++) {
        if (bsearch(&kg[i], kh, (size_t)cnt[h], sizeof *kh, by_key))
          continue;
        long a = (long)(kg[i] >> 32), b = (long)(kg[i] & 0xffffffffLL);
        int ga = find(ids, start, g, a), gb = find(ids, start, g, b);
        if (find(ids, start, h, a) < 0 || find(ids, start, h, b) < 0)
          continue; /* a cell entering or leaving the field, not a rearrangement */
        const double *pa = out->xy + 2 * (start[g] + ga), *pb = out->xy + 2 * (start[g] + gb);
        out->link[out->nlink] = (lr_kin_link){0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), pb[0] - pa[0], pb[1] - pa[1], pass};
        out->link_time[out->nlink++] = out->time[f];
      }
    }
  }
  /* velocities: central differences of each track where it has both neighbours in time, one-sided
     at its ends, 0 for a cell seen once */
  for (int f = 0; f < nf; f++)
    for (int c = start[f]; c < start[f + 1]; c++) {
      long id = -1;
      for (int k = start[f]; k < start[f + 1]; k++)
        if (ids[k].local == c - start[f])
          id = ids[k].id;
      int pf = f > 0 ? find(ids, start, f - 1, id) : -1, nf2 = f + 1 < nf ? find(ids, start, f + 1, id) : -1;
      const double *a = pf >= 0 ? out->xy + 2 * (start[f - 1] + pf) : out->xy + 2 * c;
      const double *b = nf2 >= 0 ? out->xy + 2 * (start[f + 1] + nf2) : out->xy + 2 * c;
      double ta = pf >= 0 ? out->time[f - 1] : out->time[f], tb = nf2 >= 0 ? out->time[f + 1] : out->time[f];
      out->v[2 * c] = tb > ta ? (b[0] - a[0]) / (tb - ta) : 0;
      out->v[2 * c + 1] = tb > ta ? (b[1] - a[1]) / (tb - ta) : 0;
    }
  free(byf), free(lstart), free(fill);
done:
  free(ids), free(start), free(fnum), free(cnt), free(keys);
  lr_table_free(ct);
  lr_table_free(lt);
  if (st)
    lr_tracks_free(out);
  return st;
}
