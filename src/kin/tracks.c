/* Tracked cells from experiments: frames, neighbour links and their changes. */
#include "kin/tracks.h"

#include "io/table.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void lr_tracks_free(lr_tracks *t)
{
  free(t->time), free(t->frame), free(t->xy), free(t->v);
  free(t->nb_ptr), free(t->nb), free(t->link), free(t->link_time);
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

/* What lr_tracks_read builds on the way: the tables, each frame's cells sorted by id, and each
   frame's distinct links as sorted pair keys (lo << 32 | hi). */
typedef struct {
  const char *cells_path, *links_path;
  lr_table *ct, *lt;
  size_t nc, nl;
  int nf;
  id_entry *ids;     /* per frame, sorted by id: the cell's id and its row in the frame */
  int *start, *fnum; /* first row and frame number of each frame */
  long long *keys;   /* links grouped by frame: keys + lstart[f], cnt[f] of them */
  int *lstart, *cnt;
} tracks_build;

static void build_free(tracks_build *b)
{
  free(b->ids), free(b->start), free(b->fnum), free(b->keys), free(b->lstart), free(b->cnt);
  lr_table_free(b->ct), lr_table_free(b->lt);
}

/* The cells table: frames in non-decreasing order, positions in um, no id twice in a frame. */
static int read_cells(tracks_build *b, double dt_min, double um_per_px, lr_tracks *out, lr_error *err)
{
  size_t cf, cc, cx, cy;
  if (lr_table_column(b->ct, "frame", &cf, err) || lr_table_column(b->ct, "cell", &cc, err) ||
      lr_table_column(b->ct, "x", &cx, err) || lr_table_column(b->ct, "y", &cy, err))
    return LR_EINVAL;
  size_t nc = b->nc = lr_table_nrows(b->ct);
  if (nc == 0)
    return lr_error_set(err, LR_EINVAL, "%s: no cells", b->cells_path);
  b->ids = malloc(nc * sizeof *b->ids);
  b->start = malloc((nc + 1) * sizeof *b->start);
  b->fnum = malloc((nc + 1) * sizeof *b->fnum);
  out->xy = malloc(nc * 2 * sizeof *out->xy);
  out->v = malloc(nc * 2 * sizeof *out->v);
  out->time = malloc((nc + 1) * sizeof *out->time);
  if (!b->ids || !b->start || !b->fnum || !out->xy || !out->v || !out->time)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  long prev = -1;
  int nf = 0, st;
  for (size_t r = 0; r < nc; r++) {
    long fr, id;
    double x, y;
    if ((st = integer(b->ct, r, cf, &fr, err)) || (st = integer(b->ct, r, cc, &id, err)) ||
        (st = lr_table_number(b->ct, r, cx, &x, err)) || (st = lr_table_number(b->ct, r, cy, &y, err)))
      return st;
    if (fr < prev)
      return lr_error_set(err, LR_EINVAL, "%s:%zu: column 'frame': frame %ld after frame %ld (frames out of order)",
                          b->cells_path, lr_table_line(b->ct, r), fr, prev);
    if (fr != prev) {
      b->start[nf] = (int)r;
      b->fnum[nf] = (int)fr;
      out->time[nf] = fr * dt_min / 60;
      nf++;
      prev = fr;
    }
    b->ids[r] = (id_entry){id, (int)r - b->start[nf - 1]};
    out->xy[2 * r] = x * um_per_px, out->xy[2 * r + 1] = y * um_per_px;
  }
  b->start[nf] = (int)nc;
  b->nf = out->nf = nf;
  for (int f = 0; f < nf; f++) {
    qsort(b->ids + b->start[f], (size_t)(b->start[f + 1] - b->start[f]), sizeof *b->ids, by_id);
    for (int k = b->start[f] + 1; k < b->start[f + 1]; k++)
      if (b->ids[k].id == b->ids[k - 1].id)
        return lr_error_set(err, LR_EINVAL, "%s: cell %ld is listed twice in frame %d", b->cells_path, b->ids[k].id,
                            b->fnum[f]);
  }
  return LR_OK;
}

/* The links table: each link between two known cells of its frame, as pair keys grouped by
   frame, sorted, without duplicates. */
static int read_links(tracks_build *b, lr_error *err)
{
  size_t lf, la, lb, nl = b->nl = lr_table_nrows(b->lt);
  int nf = b->nf, st = LR_OK;
  if (lr_table_column(b->lt, "frame", &lf, err) || lr_table_column(b->lt, "cell_a", &la, err) ||
      lr_table_column(b->lt, "cell_b", &lb, err))
    return LR_EINVAL;
  long long *keys = malloc((nl + 1) * sizeof *keys);
  int *lfr = malloc((nl + 1) * sizeof *lfr);
  b->cnt = calloc((size_t)nf + 1, sizeof *b->cnt);
  b->keys = malloc((nl + 1) * sizeof *b->keys);
  b->lstart = calloc((size_t)nf + 1, sizeof *b->lstart);
  if (!keys || !lfr || !b->cnt || !b->keys || !b->lstart)
    st = lr_error_set(err, LR_ENOMEM, "out of memory");
  for (size_t r = 0; r < nl && !st; r++) {
    long fr, a, c;
    if ((st = integer(b->lt, r, lf, &fr, err)) || (st = integer(b->lt, r, la, &a, err)) ||
        (st = integer(b->lt, r, lb, &c, err)))
      break;
    int f = 0;
    while (f < nf && b->fnum[f] != fr)
      f++;
    int ia = f < nf ? find(b->ids, b->start, f, a) : -1, ic = f < nf ? find(b->ids, b->start, f, c) : -1;
    if (ia < 0 || ic < 0 || a == c) {
      st = lr_error_set(err, LR_EINVAL, "%s:%zu: column '%s': link to %s cell %ld in frame %ld", b->links_path,
                        lr_table_line(b->lt, r), ia < 0 ? "cell_a" : "cell_b", a == c ? "the same" : "an unknown",
                        ia < 0 ? a : c, fr);
      break;
    }
    long lo = a < c ? a : c, hi = a < c ? c : a;
    keys[r] = ((long long)lo << 32) | hi;
    lfr[r] = f;
    b->cnt[f]++;
  }
  if (!st) { /* group per frame, then sort and drop duplicate links */
    for (int f = 0; f < nf; f++)
      b->lstart[f + 1] = b->lstart[f] + b->cnt[f];
    memset(b->cnt, 0, (size_t)nf * sizeof *b->cnt);
    for (size_t r = 0; r < nl; r++)
      b->keys[b->lstart[lfr[r]] + b->cnt[lfr[r]]++] = keys[r];
    for (int f = 0; f < nf; f++) {
      long long *k = b->keys + b->lstart[f];
      int n = b->lstart[f + 1] - b->lstart[f], m = 0;
      qsort(k, (size_t)n, sizeof *k, by_key);
      for (int i = 0; i < n; i++)
        if (i == 0 || k[i] != k[i - 1])
          k[m++] = k[i];
      b->cnt[f] = m;
    }
  }
  free(keys), free(lfr);
  return st;
}

/* Frame f's neighbour lists (CSR from its links), written at nbf; fill has room for its cells. */
static void neighbours(const tracks_build *b, int f, lr_tracks *out, int *nbf, int *fill)
{
  int n = b->start[f + 1] - b->start[f], *ptr = out->nb_ptr + b->start[f] + f;
  const long long *keys = b->keys + b->lstart[f];
  for (int c = 0; c <= n; c++)
    ptr[c] = 0;
  for (int i = 0; i < b->cnt[f]; i++) {
    ptr[find(b->ids, b->start, f, (long)(keys[i] >> 32)) + 1]++;
    ptr[find(b->ids, b->start, f, (long)(keys[i] & 0xffffffffLL)) + 1]++;
  }
  for (int c = 0; c < n; c++)
    ptr[c + 1] += ptr[c];
  memset(fill, 0, ((size_t)n + 1) * sizeof *fill);
  for (int i = 0; i < b->cnt[f]; i++) {
    int a = find(b->ids, b->start, f, (long)(keys[i] >> 32));
    int c = find(b->ids, b->start, f, (long)(keys[i] & 0xffffffffLL));
    nbf[ptr[a] + fill[a]++] = c;
    nbf[ptr[c] + fill[c]++] = a;
  }
  out->frame[f] = (lr_kin_frame){n, out->xy + 2 * b->start[f], ptr, nbf, NULL, NULL, out->v + 2 * b->start[f],
                                 out->time[f], NULL};
}

/* The link changes from frame f - 1 to f, among cells present in both. */
static void link_changes(const tracks_build *b, int f, lr_tracks *out)
{
  for (int pass = 0; pass < 2; pass++) {
    int g = pass ? f : f - 1, h = pass ? f - 1 : f; /* links of g missing from h */
    const long long *kg = b->keys + b->lstart[g], *kh = b->keys + b->lstart[h];
    for (int i = 0; i < b->cnt[g]; i++) {
      if (bsearch(&kg[i], kh, (size_t)b->cnt[h], sizeof *kh, by_key))
        continue;
      long a = (long)(kg[i] >> 32), c = (long)(kg[i] & 0xffffffffLL);
      int ga = find(b->ids, b->start, g, a), gc = find(b->ids, b->start, g, c);
      if (find(b->ids, b->start, h, a) < 0 || find(b->ids, b->start, h, c) < 0)
        continue; /* a cell entering or leaving the field, not a rearrangement */
      const double *pa = out->xy + 2 * (b->start[g] + ga), *pc = out->xy + 2 * (b->start[g] + gc);
      out->link[out->nlink] =
          (lr_kin_link){0.5 * (pa[0] + pc[0]), 0.5 * (pa[1] + pc[1]), pc[0] - pa[0], pc[1] - pa[1], pass};
      out->link_time[out->nlink++] = out->time[f];
    }
  }
}

/* Velocities: central differences of each track where it has both neighbours in time, one-sided
   at its ends, 0 for a cell seen once. */
static void velocities(const tracks_build *b, lr_tracks *out)
{
  const int *start = b->start;
  for (int f = 0; f < b->nf; f++)
    for (int c = start[f]; c < start[f + 1]; c++) {
      long id = -1;
      for (int k = start[f]; k < start[f + 1]; k++)
        if (b->ids[k].local == c - start[f])
          id = b->ids[k].id;
      int pf = f > 0 ? find(b->ids, start, f - 1, id) : -1, nx = f + 1 < b->nf ? find(b->ids, start, f + 1, id) : -1;
      const double *a = pf >= 0 ? out->xy + 2 * (start[f - 1] + pf) : out->xy + 2 * c;
      const double *e = nx >= 0 ? out->xy + 2 * (start[f + 1] + nx) : out->xy + 2 * c;
      double ta = pf >= 0 ? out->time[f - 1] : out->time[f], tb = nx >= 0 ? out->time[f + 1] : out->time[f];
      out->v[2 * c] = tb > ta ? (e[0] - a[0]) / (tb - ta) : 0;
      out->v[2 * c + 1] = tb > ta ? (e[1] - a[1]) / (tb - ta) : 0;
    }
}

int lr_tracks_read(const char *cells_path, const char *links_path, double dt_min, double um_per_px,
                   lr_tracks *out, lr_error *err)
{
  memset(out, 0, sizeof *out);
  tracks_build b = {.cells_path = cells_path, .links_path = links_path};
  int st = lr_table_read(cells_path, &b.ct, err);
  if (!st)
    st = lr_table_read(links_path, &b.lt, err);
  if (!st)
    st = read_cells(&b, dt_min, um_per_px, out, err);
  if (!st)
    st = read_links(&b, err);
  int maxn = 0, *fill = NULL;
  if (!st) {
    out->frame = calloc((size_t)b.nf, sizeof *out->frame);
    out->nb_ptr = malloc((b.nc + (size_t)b.nf) * sizeof *out->nb_ptr);
    out->nb = malloc((2 * b.nl + 1) * sizeof *out->nb);
    out->link = malloc((2 * b.nl + 1) * sizeof *out->link);
    out->link_time = malloc((2 * b.nl + 1) * sizeof *out->link_time);
    for (int f = 0; f < b.nf; f++)
      maxn = b.start[f + 1] - b.start[f] > maxn ? b.start[f + 1] - b.start[f] : maxn;
    fill = malloc(((size_t)maxn + 1) * sizeof *fill);
    if (!out->frame || !out->nb_ptr || !out->nb || !out->link || !out->link_time || !fill)
      st = lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  for (int f = 0, nbused = 0; f < b.nf && !st; f++) {
    neighbours(&b, f, out, out->nb + nbused, fill);
    nbused += 2 * b.cnt[f];
    if (f > 0)
      link_changes(&b, f, out);
  }
  if (!st)
    velocities(&b, out);
  free(fill);
  build_free(&b);
  if (st)
    lr_tracks_free(out);
  return st;
}
