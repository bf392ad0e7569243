#pragma once
// A world's team of threads (OpenMP): f(t) on each of `threads` threads, t = 0 .. threads-1.
// One thread enters no team (a team of one costs about a microsecond a stage); without
// OpenMP the team is one thread.
#if defined(_OPENMP)
#include <omp.h>
#endif

namespace granudamp {

template <class Work>
void onTeam(int threads, const Work& f) {
  if (threads == 1) {
    f(0);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
#if defined(_OPENMP)
    f(omp_get_thread_num());
#else
    f(0);
#endif
  }
}

}  // namespace granudamp
