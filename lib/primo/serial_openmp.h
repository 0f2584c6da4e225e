#pragma once
// While a SerialOpenMp lives, OpenMP parallel regions entered from any thread
// run on that thread alone. CHOLMOD's supernodal factorisation opens OpenMP
// teams of a fixed size for its copy and clearing loops (four threads on a
// 2-core machine, whatever OMP_NUM_THREADS says), which on a shared machine
// cost more in wake-ups and barriers than the loops themselves; the results
// do not depend on the team size.

namespace cf::primo {

class SerialOpenMp {
 public:
  SerialOpenMp();
  ~SerialOpenMp();
  SerialOpenMp(const SerialOpenMp&) = delete;
  SerialOpenMp& operator=(const SerialOpenMp&) = delete;

 private:
  int m_previous = -1;  ///< max-active-levels before, restored on destruction (-1: no OpenMP runtime)
};

}  // namespace cf::primo
