// One spelling per message type, whatever the wire: 'sensor_msgs/msg/PointCloud2' (ROS 2),
// 'sensor_msgs/PointCloud2' (ROS 1), 'sensor_msgs::msg::PointCloud2' (IDL) all become
// 'sensor_msgs/PointCloud2'; 'foxglove_msgs/msg/SceneUpdate' and 'foxglove.SceneUpdate'
// become 'foxglove.SceneUpdate'.

export function normalizeSchemaName(name: string): string {
  const parts = name.split(/::|\/|\./).filter((p) => p.length > 0);
  if (parts.length === 3 && parts[1] === 'msg') parts.splice(1, 1);
  if (parts.length !== 2) return name;
  const [pkg, type] = parts;
  return pkg === 'foxglove' || pkg === 'foxglove_msgs' ? `foxglove.${type}` : `${pkg}/${type}`;
}
