#ROS 2 over DDS without ROS : Fast - DDS participants that follow ROS 2's naming, type and QoS
#conventions, carrying the CDR that io / ros2_messages.h encodes.Wiring only : the CLI uses it,
#no algorithm depends on it.
slipstream_library(dds SOURCES ros_participant.cc ros2_driver.cc DEPS slipstream_io slipstream_sim
                       fastrtps fastcdr fmt::fmt)
