// ffprobe's view of a video file, for the tests that render one.
#ifndef STRATOSAT_TESTS_SUPPORT_VIDEO_PROBE_H_
#define STRATOSAT_TESTS_SUPPORT_VIDEO_PROBE_H_

#include <cstdio>
#include <string>

namespace stratosat {

// the frame count and size of the first video stream; false if ffprobe cannot read the file
inline bool ProbeVideo(const std::string& path, int* frames, int* width, int* height) {
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 "
      "-show_entries stream=nb_read_frames,width,height -of csv=p=0 '" +
      path + "'";
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) return false;
  char buf[256] = "";
  const bool got = std::fgets(buf, sizeof buf, f) != nullptr;
  const int status = pclose(f);
  // csv fields in ffprobe's stream order: width, height, nb_read_frames
  return got && status == 0 && std::sscanf(buf, "%d,%d,%d", width, height, frames) == 3;
}

// the frame count of the first video stream; -1 if ffprobe cannot read the file
inline int VideoFrameCountOf(const std::string& path) {
  int frames = 0, width = 0, height = 0;
  return ProbeVideo(path, &frames, &width, &height) ? frames : -1;
}

}  // namespace stratosat

#endif  // STRATOSAT_TESTS_SUPPORT_VIDEO_PROBE_H_
