#pragma once
// Bytes of one frame together with whatever keeps them alive (a received zmq message, a pooled
// field buffer, an encoded body). Copying a Payload shares the bytes; it never copies them.
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace kiln::bridge::wire {

struct Payload {
  std::span<const std::byte> bytes;
  std::shared_ptr<const void> owner;

  [[nodiscard]] bool empty() const noexcept { return bytes.empty(); }
  [[nodiscard]] std::size_t size() const noexcept { return bytes.size(); }

  /// Takes ownership of an encoded body.
  static Payload own(std::vector<std::byte> data) {
    auto holder = std::make_shared<std::vector<std::byte>>(std::move(data));
    return Payload{std::span<const std::byte>(*holder), holder};
  }
};

}  // namespace kiln::bridge::wire
