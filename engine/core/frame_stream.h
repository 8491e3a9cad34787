// Writing a frame in bands of rows as they are made, so a large frame is never held whole
// (docs/memory.md): the same files as writeFrame (core/frame.h) for the same pixels, PNG and EXR
// scanline images written with OpenImageIO's write_scanlines, to a temporary name that is renamed
// only when the last row is in (a failure or an early exit leaves no partial output).
#pragma once

#include <memory>
#include <string>

#include "frame.h"
#include "result.h"

namespace texmap {

// Which of a frame's per-pixel vectors the file holds (each band must have them).
struct FrameChannels {
    bool regions = false;
    bool bounds = false;
    bool boundRules = false;
};

class FrameStreamWriter {
  public:
    // `path`: .png (sRGB 8-bit RGBA) or .exr (as writeFrame: with bounds, every channel as 32-bit
    // float; without, half colour and a float region channel).
    static Result<std::unique_ptr<FrameStreamWriter>> open(const std::string& path, int width,
                                                           int height,
                                                           const FrameChannels& channels);
    ~FrameStreamWriter();  // removes the temporary unless finish() succeeded
    FrameStreamWriter(const FrameStreamWriter&) = delete;
    FrameStreamWriter& operator=(const FrameStreamWriter&) = delete;

    // The next rows, top first: band.width == width, rows [rowsWritten(), + band.height).
    Status write(const Frame& band);
    int rowsWritten() const { return rows_; }
    // After the last row: closes the file and renames it to `path`.
    Status finish();

    struct Impl;

  private:
    explicit FrameStreamWriter(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
    int rows_ = 0;
};

}  // namespace texmap
