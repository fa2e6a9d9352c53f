// H.264 MP4 encoding through a pipe to the ffmpeg program: raw RGB frames in, a file out.
//
// ffmpeg writes OUT.tmp.mp4 (beside OUT); Close() waits for it and renames the file to OUT only
// when ffmpeg succeeded, so an interrupted or failed run never leaves a half-written video under
// the final name (as AtomicFile does for text outputs). A VideoEncoder destroyed without Close()
// stops ffmpeg and removes the temporary file.
#ifndef STRATOSAT_RENDER_VIDEO_ENCODER_H_
#define STRATOSAT_RENDER_VIDEO_ENCODER_H_

#include <csignal>
#include <cstdio>
#include <string>

namespace stratosat {

// path of an executable called name on PATH, or "" when there is none
std::string FindProgram(const std::string& name);

// writes one RGB image (rows from the top) to path (PNG or any format ffmpeg infers from the name),
// scaled to out_width x out_height when those are positive; throws std::runtime_error on failure
void WriteImage(const std::string& path, const unsigned char* rgb, int width, int height,
                int out_width = 0, int out_height = 0);

class VideoEncoder {
 public:
  // out: the .mp4 to write; width, height: frame size [pixels] (even, as yuv420p needs); fps: frame
  // rate [1/s]. Throws std::runtime_error when ffmpeg is missing or cannot be started, or when
  // the arguments are out of range.
  VideoEncoder(const std::string& out, int width, int height, double fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // one frame, width * height * 3 bytes of RGB, rows from the top; throws when ffmpeg stopped
  void WriteFrame(const unsigned char* rgb);
  // finishes the file and renames it into place; throws (and removes the temporary) on failure
  void Close();

  int frames() const { return frames_; }
  const std::string& temp_path() const { return tmp_; }

 private:
  void Abort();

  std::string out_, tmp_;
  int width_, height_;
  int frames_ = 0;
  FILE* pipe_ = nullptr;
  // writing to a pipe whose reader died raises SIGPIPE: ignored while the encoder lives, so the
  // failure surfaces as a write error with ffmpeg's own message on stderr
  void (*old_sigpipe_)(int) = SIG_DFL;
};

}  // namespace stratosat

#endif  // STRATOSAT_RENDER_VIDEO_ENCODER_H_
