/* The closed loops' parameter-only values (derive/constants.py) into c[${N}], one vector for every loop of
 * the model, each loop reading its own rows (derive/templates/constants.c); c NULL: the count. */
int ${PREFIX}constants(const void * params, double * c)
{
   /* {row, index}: the record's doubles the loops read as they are (the record holds doubles only) */
   static const unsigned short copies[${N_COPIES}][2] = {
${COPIES}   };
   if (!c) return ${N};
   const double *record = (const double *)params;
   const ${PREFIX}params *p = (const ${PREFIX}params *)params;
   for (int i = 0; i < ${N_COPIES}; ++i)
      c[copies[i][0]] = record[copies[i][1]];
${VALUES}   (void)p;
   return ${N};
}
