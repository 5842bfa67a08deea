#include "engine/image/png_write_queue.hpp"

#include <algorithm>

#include "engine/image/png_io.hpp"

namespace skinview::image {

PngWriteQueue::PngWriteQueue(unsigned workers, size_t capacity, TextChunks text, StageTimes* times)
    : text_(std::move(text)),
      times_(times),
      encoders_(std::max(1u, workers)),
      queue_(std::max(1u, workers), capacity, [this](const PictureQueue::Item& item) -> Result<void> {
        const StageTimer writeTime(item.index == 0 ? times_ : nullptr, "PNG encode and write");
        return writePng(item.tag, item.picture, text_, encoders_[item.worker]);
      }) {}

}  // namespace skinview::image
