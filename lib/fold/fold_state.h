#pragma once
// state.json: the exact solver state of the last finished step (and the one
// before, for the predictor) that --resume needs to continue as if never
// stopped.

#include <string>
#include <vector>

#include "primo/rigid_motion.h"

namespace cf::fold {

/// The state after a finished step, enough to continue exactly.
struct FoldState {
  int step = 0;
  std::string input_hash;                            ///< input_hash() of mesh.fold's bytes
  std::string options_json;                          ///< options_json() of the run
  std::vector<primo::RigidMotion> motions;           ///< per unit
  std::vector<primo::RigidMotion> previous_motions;  ///< per unit at step − 1 (empty at step 0)
  std::vector<double> drive_offsets;                 ///< per crease line, degrees (FoldSequence::drive_offsets)
  std::vector<double> previous_drive_offsets;        ///< the same at step − 1 (empty: none)
};

/// 64-bit FNV-1a of the bytes, as 16 hex digits: identifies the input of a run.
std::string input_hash(const std::string& bytes);

/// state.json text; numbers as C99 hex floats, exact to the bit.
std::string state_text(const FoldState& state);
/// Reads state_text; throws cf::Error naming `name` when malformed.
FoldState parse_state(const std::string& text, const std::string& name);

}  // namespace cf::fold
