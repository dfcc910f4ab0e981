// The replay engine's workers run below the GUI thread: a nice level for the calling thread.
#pragma once

namespace skillscope::replay {

// Lowers the calling thread's priority by `nice` steps (capped at 19); best effort (a
// failure leaves it as it was). nice <= 0 does nothing.
void lower_thread_priority(int nice);

}  // namespace skillscope::replay
