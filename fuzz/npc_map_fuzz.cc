// A map-frame NPC CSV (x,y,speed, sim/npc.h).
#include <string>

#include "fuzz_invariants.h"
#include "npc_invariants.h"
#include "sim/npc.h"

using namespace slipstream;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ParseOrReject([&] {
    fuzz::RequireGoodNpcPath(
        ParseMapNpcCsv(fuzz::AsText(data, size), std::string(fuzz::kInputName)));
  });
  return 0;
}
