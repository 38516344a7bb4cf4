// The robot scene's knobs (the panel edits them; views read them on their next update).

export interface RobotSceneSettings {
  frames: { visible: boolean; axisLength: number; links: boolean };
  /** A ground grid at z = 0 of the fixed frame. Off by default over the globe: tiles are the ground. */
  grid: { visible: boolean; halfSize: number; spacing: number };
  /** Seconds of point clouds kept on screen, each in its own frame at its own time (0: latest only). */
  decaySeconds: number;
}

export function defaultSceneSettings(): RobotSceneSettings {
  return {
    frames: { visible: true, axisLength: 0.6, links: true },
    grid: { visible: false, halfSize: 50, spacing: 1 },
    decaySeconds: 0,
  };
}
