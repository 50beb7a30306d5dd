#pragma once
// Field arrays in and out of a window. Received fields are views on the received frames (no copy);
// outgoing fields live in pooled buffers that libzmq sends without copying and hands back when done
// (chunks below 4 KiB are copied into the frame: lending them would cost more than the copy).
#include <cstddef>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "kiln/bridge/fields.hpp"
#include "kiln/bridge/settings.hpp"

namespace kiln::bridge {

namespace detail {
struct FieldChunk {
  std::size_t offset = 0;             // first value of this chunk in the array
  std::span<const double> values;     // aligned view on the received frame (or a private copy)
  std::shared_ptr<const void> owner;  // keeps the frame alive
};
class BufferPool;
struct SessionCore;
}  // namespace detail

/// One received array: spec().components values per item, items() items (cells).
class Field {
 public:
  Field(FieldSpec spec, std::size_t size, std::vector<detail::FieldChunk> chunks);
  [[nodiscard]] const FieldSpec& spec() const noexcept { return spec_; }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] std::size_t items() const noexcept { return spec_.components ? size_ / spec_.components : 0; }
  /// All values, contiguous. A field that came in one frame is a view on it; a chunked one is
  /// joined into one array on the first call (one copy), or use chunks() / copy_to.
  [[nodiscard]] std::span<const double> values() const;
  [[nodiscard]] double operator[](std::size_t i) const { return values()[i]; }
  void copy_to(std::span<double> out) const;
  [[nodiscard]] const std::vector<detail::FieldChunk>& chunks() const noexcept { return chunks_; }

 private:
  FieldSpec spec_;
  std::size_t size_ = 0;
  std::vector<detail::FieldChunk> chunks_;
  mutable std::shared_ptr<std::vector<double>> joined_;
};

/// The fields the peer sent in one window, in schema order.
class Fields {
 public:
  Fields() = default;
  Fields(Window window, std::vector<Field> fields);
  [[nodiscard]] const Window& window() const noexcept { return window_; }
  [[nodiscard]] bool has(std::string_view name) const noexcept;
  /// Throws std::out_of_range naming the fields present.
  [[nodiscard]] const Field& operator[](std::string_view name) const;
  [[nodiscard]] bool has(FieldId f) const noexcept { return has(name_of(f)); }
  [[nodiscard]] const Field& operator[](FieldId f) const { return (*this)[name_of(f)]; }
  /// Views of the received fields of one direction, e.g. views<GasViews>() (an empty span for a
  /// field not exchanged).
  template <class Views>
  [[nodiscard]] Views views() const {
    Views v;
    for (const auto f : v.ids())
      if (has(f)) v[f] = (*this)[f].values();
    return v;
  }
  [[nodiscard]] std::size_t size() const noexcept { return fields_.size(); }
  [[nodiscard]] auto begin() const noexcept { return fields_.begin(); }
  [[nodiscard]] auto end() const noexcept { return fields_.end(); }

 private:
  Window window_;
  std::vector<Field> fields_;
};

/// Arrays this side sends in one window, one per negotiated field, sized from the schema.
/// Fill them, then pass the outbox to send(); the bridge sends the buffers without copying (small
/// chunks are copied).
class Outbox {
 public:
  enum class Init { zero, none };  // none: the caller overwrites every value (saves a pass)

  Outbox() = default;
  Outbox(Outbox&&) noexcept = default;
  Outbox& operator=(Outbox&&) noexcept = default;
  ~Outbox() = default;

  [[nodiscard]] bool has(std::string_view name) const noexcept;
  /// Writable values of a field; throws std::out_of_range naming the negotiated fields.
  [[nodiscard]] std::span<double> operator[](std::string_view name);
  /// Copies `values` into the field (size checked).
  void set(std::string_view name, std::span<const double> values);
  [[nodiscard]] bool has(FieldId f) const noexcept { return has(name_of(f)); }
  [[nodiscard]] std::span<double> operator[](FieldId f) { return (*this)[name_of(f)]; }
  void set(FieldId f, std::span<const double> values) { set(name_of(f), values); }
  [[nodiscard]] const std::vector<FieldSpec>& fields() const noexcept;
  [[nodiscard]] std::size_t items() const noexcept { return items_; }

 private:
  friend struct detail::SessionCore;
  std::shared_ptr<const std::vector<FieldSpec>> specs_;  // the session's list (shared, not copied per window)
  std::vector<std::shared_ptr<double[]>> buffers_;
  std::vector<std::size_t> sizes_;
  std::size_t items_ = 0;
};

}  // namespace kiln::bridge
