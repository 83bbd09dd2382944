${BANNER}/* The single-precision build of ${ns}_controller.c (float, names ${ns}_f32_*): that source with EXO_SINGLE,
 * for a build that compiles both precisions' files with one set of flags (exogen's runtime, an FMU). */
#ifndef EXO_SINGLE
#define EXO_SINGLE 1
#endif
#include "${ns}_controller.c"
