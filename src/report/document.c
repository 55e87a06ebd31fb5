/* The document: a preamble with every package the parts use, then the parts. */
#include "report/document.h"

#include "io/atomic.h"
#include "report/latex.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int ends_with(const char *s, const char *tail)
{
  size_t n = strlen(s), m = strlen(tail);
  return n >= m && !strcmp(s + n - m, tail);
}

/* The body of a standalone document (the lines between \begin{document} and \end{document}), or
   a bare tabular (as paper-statistics.tex) scaled to the text width. */
static int copy_body(FILE *out, const char *part, lr_error *err)
{
  FILE *fp = fopen(part, "r");
  if (!fp)
    return lr_error_set(err, LR_EIO, "%s: %s", part, strerror(errno));
  char line[8192];
  int in = 0, standalone = 0;
  while (fgets(line, sizeof line, fp))
    standalone |= strstr(line, "\\begin{document}") != NULL;
  rewind(fp);
  if (!standalone)
    fputs("\\begin{table}[h!]\n\\centering\n\\resizebox{\\textwidth}{!}{%\n", out);
  while (fgets(line, sizeof line, fp)) {
    if (strstr(line, "\\end{document}"))
      in = 0;
    if ((in || !standalone) && line[0] != '%')
      fputs(line, out);
    if (strstr(line, "\\begin{document}"))
      in = 1;
  }
  if (!standalone)
    fputs("}\n\\end{table}\n", out);
  int bad = ferror(fp);
  fclose(fp);
  return bad ? lr_error_set(err, LR_EIO, "%s: read error", part) : LR_OK;
}

/* A figure: the caption is the first line of NAME.gp without its "# ". */
static int figure(FILE *out, const char *part, const char *dir, lr_error *err)
{
  char abs[PATH_MAX], gp[PATH_MAX + 8], caption[1024] = "";
  if (!realpath(part, abs))
    return lr_error_set(err, LR_EIO, "%s: %s", part, strerror(errno));
  snprintf(gp, sizeof gp, "%.*s.gp", (int)(strlen(part) - 4), part);
  FILE *fp = fopen(gp, "r");
  if (fp) {
    if (fgets(caption, sizeof caption, fp) && caption[0] == '#') {
      caption[strcspn(caption, "\n")] = '\0';
      memmove(caption, caption + 2, strlen(caption + 2) + 1);
    } else
      caption[0] = '\0';
    fclose(fp);
  }
  size_t nd = strlen(dir);
  const char *ref = !strncmp(abs, dir, nd) && abs[nd] == '/' ? abs + nd + 1 : abs;
  fprintf(out, "\\begin{figure}[h!]\n\\centering\n\\includegraphics[width=0.9\\textwidth]{%s}\n\\caption{", ref);
  lr_tex_text(out, caption[0] ? caption : part);
  fputs(" (", out);
  lr_tex_text(out, part);
  fputs(")}\n\\end{figure}\n\\clearpage\n", out);
  return LR_OK;
}

int lr_document_write(const char *path, const char *title, const char *const *parts, int n, lr_error *err)
{
  char dir[PATH_MAX], tmp[PATH_MAX];
  snprintf(tmp, sizeof tmp, "%s", path);
  char *slash = strrchr(tmp, '/');
  if (slash)
    *slash = '\0';
  if (!realpath(slash ? tmp : ".", dir))
    return lr_error_set(err, LR_EIO, "%s: %s", slash ? tmp : ".", strerror(errno));
  lr_atomic a;
  if (lr_atomic_open(&a, path, err))
    return LR_EIO;
  lr_tex_begin(a.fp, 1);
  fputs("\\section*{", a.fp);
  lr_tex_text(a.fp, title);
  fputs("}\nEvery number and figure below was computed by liverheo from the files of its repository "
        "(rheo-sweep, rheo-report, rheo-pipeline); the source of each is named beside it.\n", a.fp);
  int st = LR_OK;
  for (int k = 0; k < n && !st; k++) {
    if (ends_with(parts[k], ".tex")) {
      st = copy_body(a.fp, parts[k], err);
      fputs("\\begin{center}\\small source: ", a.fp); /* floats and their source stay together */
      lr_tex_text(a.fp, parts[k]);
      fputs("\\end{center}\n\\clearpage\n", a.fp);
    } else if (ends_with(parts[k], ".png"))
      st = figure(a.fp, parts[k], dir, err);
    else
      st = lr_error_set(err, LR_EINVAL, "%s: a part is a generated .tex table or a .png figure", parts[k]);
  }
  fputs("\\end{document}\n", a.fp);
  if (st) {
    lr_atomic_abort(&a);
    return st;
  }
  return lr_atomic_commit(&a, err);
}
