// Reads a race's MCAP log with independent readers, as Foxglove does: @mcap/core (indexed and
// streamed, CRCs checked), fzstd / lz4js for the chunks, @foxglove/rosmsg + rosmsg2-serialization
// to decode the CDR of every topic with the schemas the file carries.
//   node web/test/mcap_log_test.mjs LOG.mcap RESULT.json [--partial | --tracks]
// RESULT.json is `slipstream race --json` of the same run; --partial: the race was interrupted;
// --tracks: it raced with perception.lanes.method tracks, and the tracked / predicted objects
// must be there and lie on the NPCs.
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { crc32 } from "@foxglove/crc";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { decompress as zstdDecompress } from "fzstd";
import lz4 from "lz4js";
import { open, readFile } from "node:fs/promises";

const [logPath, resultPath, flag] = process.argv.slice(2);
if (!logPath || !resultPath) {
  console.error("usage: mcap_log_test.mjs LOG.mcap RESULT.json [--partial]");
  process.exit(2);
}
const partial = flag === "--partial";
const tracks = flag === "--tracks";
const result = JSON.parse(await readFile(resultPath, "utf8"));
const failures = [];
const check = (ok, what) => {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures.push(what);
};
const decompressHandlers = {
  zstd: (buffer, size) => zstdDecompress(buffer, new Uint8Array(Number(size))),
  lz4: (buffer) => new Uint8Array(lz4.decompress(buffer)),
};

// ---- indexed: footer → summary → chunk indexes → message indexes ----
const handle = await open(logPath, "r");
const readable = {
  size: async () => BigInt((await handle.stat()).size),
  read: async (offset, length) => {
    const buffer = new Uint8Array(Number(length));
    await handle.read(buffer, 0, Number(length), Number(offset));
    return buffer;
  },
};
const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
check(reader.header.profile === "ros2", `profile ros2 (${reader.header.profile})`);
check(reader.chunkIndexes.length > 0, `chunk indexes in the summary (${reader.chunkIndexes.length})`);
const stats = reader.statistics;
check(stats && stats.messageCount > 0n, `statistics: ${stats?.messageCount} messages`);

const expected = {
  "/sensing/lidar/points": "sensor_msgs/msg/PointCloud2",
  "/localization/odometry": "nav_msgs/msg/Odometry",
  "/tf": "tf2_msgs/msg/TFMessage",
  "/perception/lane_occupancy": "slipstream_msgs/msg/LaneOccupancy",
  "/planning/lane_decision": "slipstream_msgs/msg/LaneDecision",
  "/planning/trajectory": "autoware_auto_planning_msgs/msg/Trajectory",
  "/control/command": "autoware_auto_control_msgs/msg/AckermannControlCommand",
  "/markers": "visualization_msgs/msg/MarkerArray",
  "/race/score": "slipstream_msgs/msg/RaceScore",
};
const npcs = partial ? 0 : result.npcs;
for (let i = 1; i <= npcs; ++i) expected[`/npc/npc${i}/odometry`] = "nav_msgs/msg/Odometry";
const trackedTopic = "/perception/object_recognition/tracking/objects";
const predictedTopic = "/perception/object_recognition/objects";
if (tracks) {
  expected[trackedTopic] = "autoware_auto_perception_msgs/msg/TrackedObjects";
  expected[predictedTopic] = "autoware_auto_perception_msgs/msg/PredictedObjects";
}

const channels = new Map();  // topic → { id, reader }
for (const [id, channel] of reader.channelsById) {
  const schema = reader.schemasById.get(channel.schemaId);
  channels.set(channel.topic, {
    id, schemaName: schema.name, encoding: channel.messageEncoding, schemaEncoding: schema.encoding,
    reader: new MessageReader(parse(new TextDecoder().decode(schema.data), { ros2: true })),
  });
}
const decoded = new Map();  // topic → [first, last]
for (const [topic, type] of Object.entries(expected)) {
  const c = channels.get(topic);
  check(c !== undefined, `channel ${topic}`);
  if (!c) continue;
  check(c.schemaName === type && c.encoding === "cdr" && c.schemaEncoding === "ros2msg",
    `${topic}: ${c.schemaName}, ${c.schemaEncoding}/${c.encoding}`);
  const count = stats.channelMessageCounts.get(c.id) ?? 0n;
  check(count > 0n, `${topic}: ${count} messages`);
}

// Every message of every channel decodes; keep the first and last of each.
let total = 0n;
let lastTime = -1n;
let ordered = true;
const perChannel = new Map();
// The tracked cars against the NPCs' own odometry at the same log time (both in map).
const npcAt = new Map();  // topic → [x, y]
let objects = 0, onAnNpc = 0, predictedPaths = 0, goodPaths = 0, labelled = 0;
for await (const m of reader.readMessages()) {
  const topic = reader.channelsById.get(m.channelId).topic;
  const msg = channels.get(topic).reader.readMessage(m.data);
  if (topic.startsWith("/npc/")) npcAt.set(topic, [msg.pose.pose.position.x, msg.pose.pose.position.y]);
  if (topic === trackedTopic) {
    for (const o of msg.objects) {
      ++objects;
      const p = o.kinematics.pose_with_covariance.pose.position;
      const nearest = Math.min(...[...npcAt.values()].map(([x, y]) => Math.hypot(x - p.x, y - p.y)));
      onAnNpc += nearest < 3 ? 1 : 0;
      labelled += o.classification.length === 1 && o.classification[0].label === 1 &&
        o.object_id.uuid.length === 16 && o.shape.dimensions.x > 4 ? 1 : 0;
    }
  }
  if (topic === predictedTopic) {
    for (const o of msg.objects) {
      ++predictedPaths;
      const path = o.kinematics.predicted_paths[0]?.path ?? [];
      goodPaths += o.kinematics.predicted_paths.length === 1 && path.length > 10 && path.length <= 100 ? 1 : 0;
    }
  }
  if (!decoded.has(topic)) decoded.set(topic, [msg, msg]);
  decoded.get(topic)[1] = msg;
  perChannel.set(topic, (perChannel.get(topic) ?? 0n) + 1n);
  if (m.logTime < lastTime) ordered = false;
  lastTime = m.logTime;
  ++total;
}
check(total === stats.messageCount, `indexed read: ${total} messages decoded`);
check(ordered, "indexed read returns messages in log-time order");

// ---- content ----
const cloud = decoded.get("/sensing/lidar/points")?.[1];
if (cloud) {
  const names = cloud.fields.map((f) => f.name).join(",");
  check(names === "x,y,z,intensity,ring,ground,lane", `PointCloud2 fields ${names}`);
  check(cloud.width > 1000 && cloud.data.length === cloud.width * cloud.point_step,
    `PointCloud2 ${cloud.width} points of ${cloud.point_step} bytes`);
  const view = new DataView(cloud.data.buffer, cloud.data.byteOffset, cloud.data.byteLength);
  let ground = 0, laned = 0;
  for (let i = 0; i < cloud.width; ++i) {
    ground += view.getUint8(i * cloud.point_step + 18);
    laned += view.getUint8(i * cloud.point_step + 19) ? 1 : 0;
  }
  check(ground > 0 && ground < cloud.width, `ground labels: ${ground} of ${cloud.width}`);
  console.log(`     ${laned} points labelled with a lane in the last scan`);
}
const odometry = decoded.get("/localization/odometry");
if (odometry) {
  const [first, last] = odometry;
  check(first.header.frame_id === "map" && first.child_frame_id === "base_link", "odometry frames map → base_link");
  const q = last.pose.pose.orientation;
  check(Math.abs(Math.hypot(q.x, q.y, q.z, q.w) - 1) < 1e-9, "odometry orientation is a unit quaternion");
  const moved = Math.hypot(last.pose.pose.position.x - first.pose.pose.position.x,
    last.pose.pose.position.y - first.pose.pose.position.y);
  check(partial || moved < 200, `odometry: the lap ends near its start (${moved.toFixed(1)} m apart)`);
}
const tf = decoded.get("/tf")?.[1];
if (tf) check(tf.transforms.length === 1 + npcs || partial, `tf: ${tf.transforms.length} transforms`);
const trajectory = decoded.get("/planning/trajectory")?.[1];
if (trajectory) {
  check(trajectory.points.length >= 100, `trajectory: ${trajectory.points.length} points`);
  const p = trajectory.points;
  check(p.every((x) => Number.isFinite(x.longitudinal_velocity_mps)), "trajectory speeds finite");
  check(p[p.length - 1].time_from_start.sec > 0, "trajectory time_from_start grows");
}
const command = decoded.get("/control/command")?.[1];
if (command) check(Number.isFinite(command.lateral.steering_tire_angle) && Number.isFinite(command.longitudinal.acceleration), "command decodes");
const decision = decoded.get("/planning/lane_decision")?.[1];
if (decision) check(["outer", "center", "inner", "optimized"].includes(decision.selected_lane), `lane decision: ${decision.selected_lane} (${decision.reason})`);
const occupancy = decoded.get("/perception/lane_occupancy");
if (occupancy) check(occupancy[0].outer >= 0 && Number.isFinite(occupancy[0].compute_time), "lane occupancy decodes");
const markers = decoded.get("/markers");
if (markers) {
  const namespaces = new Set(markers[0].markers.map((m) => m.ns));
  check(["track_bounds", "lanes", "raceline"].every((n) => namespaces.has(n)), `static markers: ${[...namespaces].join(", ")}`);
  check(markers[1].markers.some((m) => m.ns === "cars" && m.type === 1), "car boxes");
}
const score = decoded.get("/race/score")?.[1];
if (score) {
  check(Math.abs(score.time - result.time) < 1e-9 && score.contacts === result.contacts &&
    score.overtakes === result.overtakes && score.has_finished === Boolean(result.hasFinished),
    `score ${score.time.toFixed(3)} s, ${score.contacts} contacts, ${score.overtakes} overtakes = race --json`);
}

if (tracks) {
  check(objects > 0 && onAnNpc >= 0.9 * objects,
    `tracked objects: ${onAnNpc} of ${objects} within 3 m of an NPC's odometry`);
  check(labelled === objects, `tracked objects: ${labelled} of ${objects} a CAR with a UUID and a box`);
  check(predictedPaths === objects && goodPaths === predictedPaths,
    `predicted objects: ${goodPaths} of ${predictedPaths} with one path of 11..100 poses`);
} else {
  check(!channels.has(trackedTopic), "no tracked objects without the tracks method");
}

// ---- streamed from the first byte, every record and CRC checked ----
const bytes = new Uint8Array(await readFile(logPath));
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(bytes);
let streamed = 0n, dataEnd = null, footer = null, offset = 0;
for (let record; (record = stream.nextRecord()); ) {
  if (record.type === "Message") ++streamed;
  if (record.type === "DataEnd") dataEnd = record;
  if (record.type === "Footer") footer = record;
}
check(stream.done(), "stream reader reached the end magic");
check(streamed === stats.messageCount, `streamed: ${streamed} messages`);
check(footer !== null && dataEnd !== null, "Data End and Footer records present");
if (dataEnd && footer) {
  // The data section's CRC: every byte before the Data End record (its 13 bytes end at summaryStart).
  const dataEndAt = Number(footer.summaryStart) - 13;
  offset = dataEndAt;
  check(crc32(bytes.subarray(0, offset)) === dataEnd.dataSectionCrc, "data section CRC matches");
}
await handle.close();
if (failures.length) {
  console.error(`mcap_log_test: ${failures.length} check(s) failed`);
  process.exit(1);
}
console.log("mcap_log_test: all checks passed");
