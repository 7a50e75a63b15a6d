// Linked into every test program and executable of a sanitized build
// (binpick_sanitized_program in the top-level CMakeLists): OpenCV runs its
// parallel_for_ on the calling thread. Debian's OpenCV runs it on oneTBB,
// which is not instrumented, and whose workers outlive main():
// - ThreadSanitizer cannot see TBB's workers wait, so their reads of the
//   caller's buffers and stack read as races (seen in every TrialRun test:
//   the Kinect noise's row blocks);
// - LeakSanitizer's check at exit stops every thread with ptrace while TBB's
//   own exit code releases its workers; a worker exiting at that moment
//   makes it fail with "LeakSanitizer has encountered a fatal error" and no
//   report (seen once, in Sweep.ThreeShardsMergedAreTheWhole, as a `binpick
//   sweep --shard 1/3` process exited; our reading of that one failure).
// OPENCV_FOR_THREADS_NUM=1 does not reach the TBB backend; setNumThreads(1)
// does. The same binpick code runs, on one thread; binpick's own threads (the
// runner, the servers, the clients) are what the sanitizers check.
#include <opencv2/core/utility.hpp>

namespace {
const bool kOpenCvSerial = [] {
  cv::setNumThreads(1);
  return true;
}();
}  // namespace
