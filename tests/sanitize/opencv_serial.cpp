// Linked into the test programs of a ThreadSanitizer build (tests/CMakeLists):
// OpenCV runs its parallel_for_ on the calling thread. Debian's OpenCV runs
// it on oneTBB, which is not instrumented: TSan cannot see TBB's workers
// wait, so their reads of the caller's buffers and stack read as races
// (seen in every TrialRun test: the Kinect noise's row blocks).
// OPENCV_FOR_THREADS_NUM=1 does not reach the TBB backend; setNumThreads(1)
// does. binpick's own threads (the runner, the servers, the clients) are what
// TSan checks.
#include <opencv2/core/utility.hpp>

namespace {
const bool kOpenCvSerial = [] {
  cv::setNumThreads(1);
  return true;
}();
}  // namespace
