# Sourced by the DDS tests with a scratch directory in $tmp. On a host with only a loopback,
# which has no MULTICAST flag, Cyclone would wait for its periodic unicast discovery
# (ros2-dds-interop.md §5): tell it lo can multicast. Elsewhere both sides use the host's
# interfaces, as ROS 2 nodes would.
up=0
for state in /sys/class/net/*/operstate; do
  case $state in */lo/operstate) ;; *) [ "$(cat "$state")" = up ] && up=1 ;; esac
done
if [ $up -eq 0 ]; then
  cat >"$tmp/cyclone.xml" <<'XML'
<CycloneDDS><Domain><General><Interfaces>
  <NetworkInterface name="lo" multicast="true"/>
</Interfaces></General></Domain></CycloneDDS>
XML
  export CYCLONEDDS_URI="file://$tmp/cyclone.xml"
fi
