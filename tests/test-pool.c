/* Exact pooling of summaries: pooled statistics must equal those of the concatenated samples
   (closed form), and the paper's WT tau groups pool to R's 100.086956521739, 17.685158244539 (n 23). */
#include "stats/pool.h"
#include "stats/describe.h"
#include "tap.h"

int main(void)
{
  const double a[] = {1, 4, 2, 8}, b[] = {5, 7, 3}, all[] = {1, 4, 2, 8, 5, 7, 3};
  lr_summary s[2] = {{lr_describe_mean(a, 4), lr_describe_sd(a, 4), 4},
                     {lr_describe_mean(b, 3), lr_describe_sd(b, 3), 3}},
             out;
  lr_error err;
  TAP_OK(lr_pool(s, 2, &out, &err) == 0);
  tap_close(out.n, 7, 0, "pooled n");
  tap_close(out.mean, lr_describe_mean(all, 7), 1e-14, "pooled mean equals the mean of the union");
  tap_close(out.sd, lr_describe_sd(all, 7), 1e-14, "pooled sd equals the sd of the union");

  /* R: N <- 23; M <- (11*98 + 12*102)/N; sqrt((10*19^2 + 11*17^2 + 11*(98-M)^2 + 12*(102-M)^2)/22) */
  lr_summary tau[2] = {{98, 19, 11}, {102, 17, 12}};
  TAP_OK(lr_pool(tau, 2, &out, &err) == 0);
  tap_close(out.mean, 100.086956521739, 1e-12, "WT tau pooled mean");
  tap_close(out.sd, 17.685158244539, 1e-12, "WT tau pooled sd");

  lr_summary bad = {1, -1, 3};
  TAP_OK(lr_pool(&bad, 1, &out, &err) != 0);
  TAP_OK(lr_pool(s, 0, &out, &err) != 0);
  return tap_done();
}
