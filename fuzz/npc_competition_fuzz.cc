// The competition's NPC CSV (x,y,z,rx,ry,rz,speed in LGSVL's frame, sim/npc.h).
#include <string>

#include "fuzz_invariants.h"
#include "npc_invariants.h"
#include "sim/npc.h"

using namespace slipstream;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ParseOrReject([&] {
    fuzz::RequireGoodNpcPath(
        ParseCompetitionNpcCsv(fuzz::AsText(data, size), std::string(fuzz::kInputName)));
  });
  return 0;
}
