#pragma once
/// Thread count of the image-processing library behind perception (OpenCV).
/// The stack runs single-threaded by default in eval so that stage timings are
/// one core's CPU time; a deployment may give perception more threads.

namespace autograsp::perception {

/// Sets how many threads OpenCV may use (1 = the calling thread only).
void SetImageThreads(int n);

}  // namespace autograsp::perception
