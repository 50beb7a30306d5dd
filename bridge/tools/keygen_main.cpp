// kiln-bridge-keygen: prints a new CURVE key pair (Z85) for the bridge's optional tcp encryption.
//   kiln-bridge-keygen > controller.keys     # public=..., secret=...
#include <array>
#include <cstdio>

#include <zmq.h>

int main() {
  std::array<char, 41> pub{}, sec{};
  if (zmq_curve_keypair(pub.data(), sec.data()) != 0) {
    std::fprintf(stderr, "kiln-bridge-keygen: this libzmq has no CURVE support\n");
    return 1;
  }
  std::printf("public=%s\nsecret=%s\n", pub.data(), sec.data());
  return 0;
}
