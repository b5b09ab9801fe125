#pragma once
// One DDS reader with a waitset on its data: wait for samples, then take them in batches,
// loaned (no copies) and handed back to the middleware even when the visitor throws.
#include <array>
#include <chrono>
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "hal/dds/DdsDomain.hpp"

namespace nurbsd::hal {

class DdsReader {
 public:
  // Takes ownership of `reader`, a reader made by `domain`.
  DdsReader(const DdsDomain& domain, dds_entity_t reader);

  dds_entity_t get() const { return reader_.get(); }
  // Blocks until samples may be waiting or `timeout` passed.
  void wait(std::chrono::nanoseconds timeout) const;

  // Calls visit(const Sample&, const dds_sample_info_t&) for every valid sample waiting, or for
  // the first `max` of them; `from` is this reader or a condition on it (only its samples).
  template <typename Sample, typename Visit>
  std::size_t take_each(Visit&& visit, dds_entity_t from = 0, std::size_t max = SIZE_MAX) const {
    constexpr std::size_t batch = 16;
    const dds_entity_t source = from != 0 ? from : reader_.get();
    std::size_t taken = 0;
    while (taken < max) {
      std::array<void*, batch> samples{};
      std::array<dds_sample_info_t, batch> infos{};
      const std::size_t want = std::min(batch, max - taken);
      const dds_return_t count = dds_take(source, samples.data(), infos.data(), want, static_cast<uint32_t>(want));
      if (count <= 0) break;
      taken += static_cast<std::size_t>(count);
      const Loan loan{source, samples.data(), count};
      for (dds_return_t i = 0; i < count; ++i) {
        if (infos[i].valid_data) visit(*static_cast<const Sample*>(samples[i]), infos[i]);
      }
      if (static_cast<std::size_t>(count) < want) break;
    }
    return taken;
  }

 private:
  struct Loan {
    dds_entity_t reader;
    void** samples;
    dds_return_t count;
    ~Loan() { dds_return_loan(reader, samples, count); }
  };

  DdsEntity reader_;
  DdsEntity waitset_;
};

}  // namespace nurbsd::hal
