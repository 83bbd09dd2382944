
/* A body is the ideal loop's NAME and its extended twin's NAME_x (plant friction and actuator limit): the
 * includer includes this file twice, with EXO_X 0 and 1, and EXO_XSEL(ideal, extended) is the value of the
 * loop compiled (derive/kernels.py twin). */
#undef EXO_XSEL
#if EXO_X
#define EXO_XSEL(ideal, extended) (extended)
#else
#define EXO_XSEL(ideal, extended) (ideal)
#endif

