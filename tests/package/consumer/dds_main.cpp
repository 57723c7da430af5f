// Built against an installed Argus with DDS (Argus::dds, which brings Argus::msgs): the seam's
// headers include the fastddsgen-generated types, so this compiling shows they were installed.
#include "argus/dds/contract.hpp"
#include "argus/dds/convert.hpp"

#include <cstdio>

int main() {
  argus::TickMessage message;
  message.round = 7;
  const argus::msg::Tick tick = argus::dds::to_wire(message);
  std::printf("protocol %u topics %zu tick_round %u\n", argus::dds::protocol_version(),
              argus::dds::wire_contract().size(), static_cast<unsigned>(tick.round()));
  return 0;
}
