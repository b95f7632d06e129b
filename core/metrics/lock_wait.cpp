#include "core/metrics/lock_wait.hpp"

namespace pedilab {

namespace {
thread_local double waited = 0.0;
}  // namespace

double lock_wait_seconds() { return waited; }

namespace detail {
void add_lock_wait(double seconds) { waited += seconds; }
}  // namespace detail

}  // namespace pedilab
