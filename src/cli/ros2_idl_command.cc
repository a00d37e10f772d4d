// `slipstream ros2-idl`: the IDL of every ROS 2 type slipstream logs and publishes, named as
// ROS 2 registers them in DDS, for a DDS peer without ROS 2 (io/ros2_idl.h, docs/ros2.md).
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "common/input_error.h"
#include "io/ros2_idl.h"

namespace slipstream::cli {

Command AddRos2IdlCommand(CLI::App& app) {
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "ros2-idl",
      "Print the OMG IDL of the ROS 2 messages `race --log` and `race --ros2` carry, in the "
      "modules and names DDS sees ROS 2 types by (pkg::msg::dds_::Type_), generated from the "
      "same .msg texts as the MCAP schemas: feed it to Cyclone DDS's idlc or another IDL "
      "compiler to talk to slipstream from plain DDS");
  cmd->add_option("--out", *out, "write the IDL to this file instead of standard output");
  return {cmd, [out] {
            const std::string idl = ros2::DdsIdl(ros2::AllMessageTypes());
            if (out->empty()) {
              std::cout << idl;
              return 0;
            }
            std::ofstream file(*out, std::ios::binary);
            file << idl;
            if (!file.good()) throw InputError(fmt::format("--out {}: cannot be written", *out));
            return 0;
          }};
}

}  // namespace slipstream::cli
