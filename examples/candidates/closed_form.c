/* An arcverify candidate (docs/design.md §6, protocol 1) in one C file: the corrected closed form.
 * Built by CMake as build/examples/candidates/closed_form_c;
 *     arcverify run --grid G --candidate c_impl=build/examples/candidates/closed_form_c
 * The requests are arcverify's own, one flat JSON object a line; this reads the fields it
 * needs with sscanf rather than carrying a JSON parser, and answers with %.17g (round trip). */
#include <math.h>
#include <stdio.h>
#include <string.h>

static int field(const char* line, const char* key, double* out) {
  char pattern[32];
  snprintf(pattern, sizeof pattern, "\"%s\":", key);
  const char* at = strstr(line, pattern);
  return at && sscanf(at + strlen(pattern), "%lf", out) == 1;
}

static int id_of(const char* line, char* id, size_t size) {
  const char* at = strstr(line, "\"id\":\"");
  if (!at) return 0;
  at += 6;
  const char* end = strchr(at, '"');
  if (!end || (size_t)(end - at) >= size) return 0;
  memcpy(id, at, (size_t)(end - at));
  id[end - at] = '\0';
  return 1;
}

int main(void) {
  static char line[1 << 16];
  while (fgets(line, sizeof line, stdin)) {
    char id[512];
    double n, tf, phi, c;
    if (strstr(line, "\"hello\"")) {
      printf("{\"name\":\"closed_form.c\",\"version\":\"1.0\"}\n");
    } else if (id_of(line, id, sizeof id) && field(line, "n", &n) && field(line, "tf", &tf) &&
               field(line, "phi", &phi) && field(line, "c", &c)) {
      const double kappa = phi * tf * tf / c;
      const double velocity_peak = sqrt(kappa) * pow((n - 1.0) / (n - 2.0), n - 2); /* (8a) */
      const double end_deceleration = kappa / (n - 1.0);
      const double theta2 = velocity_peak < end_deceleration ? velocity_peak : end_deceleration;
      const double lambda2 = theta2 / pow(tf, n - 1);
      const double lambda1 = -(n - 1.0) / (n * tf) * lambda2; /* (8b) */
      printf("{\"id\":\"%s\",\"lambda1\":%.17g,\"lambda2\":%.17g,\"s_max\":%.17g}\n", id, lambda1,
             lambda2, c * theta2 / n);
    } else {
      printf("{\"status\":\"failed\",\"message\":\"not a request\"}\n");
    }
    fflush(stdout);
  }
  return 0;
}
