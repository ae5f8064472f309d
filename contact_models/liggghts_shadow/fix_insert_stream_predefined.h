// Replaces the Debian libliggghts-dev stub, which derives from FixInsertStream without including it.
// The style insert/stream/predefined is not compiled into the Debian library, so pair_gran_base.h only
// ever sees an empty list of these fixes; this declaration lets it compile.
#ifndef LIGGGHTS_ROUGH_FIX_INSERT_STREAM_PREDEFINED_H
#define LIGGGHTS_ROUGH_FIX_INSERT_STREAM_PREDEFINED_H
#include "fix_insert_stream.h"
namespace LAMMPS_NS {
class FixInsertStreamPredefined : public FixInsertStream {
 public:
  void copy_history(const int, const int, double *const) const {}
};
}  // namespace LAMMPS_NS
#endif
