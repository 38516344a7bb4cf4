// Robot descriptions, joint states and GNSS fixes.

import type { CovarianceType, GnssFix, GnssStatus, JointStates, RobotDescription } from '../../../core/messages/index.js';
import { frameOf, list, num, numbers, obj, stampOf, str, time, type Obj } from './values.js';

function fromString(m: Obj): RobotDescription {
  return { kind: 'robot-description', urdf: str(m.data) };
}

/** Arrays may be shorter than `name` (or empty): missing values are NaN, not 0. */
function fromRosJointState(m: Obj): JointStates {
  const names = list(m.name), pos = numbers(m.position), vel = numbers(m.velocity), eff = numbers(m.effort);
  return {
    kind: 'joint-states', stamp: stampOf(m),
    joints: names.map((n, i) => ({ name: str(n), position: pos[i] ?? NaN, velocity: vel[i] ?? NaN, effort: eff[i] ?? NaN })),
  };
}

function fromFoxgloveJointStates(m: Obj): JointStates {
  return {
    kind: 'joint-states', stamp: time(m.timestamp),
    joints: list(m.joints).map((j) => {
      const o = obj(j);
      return { name: str(o.name), position: num(o.position, NaN), velocity: num(o.velocity, NaN), effort: num(o.effort, NaN) };
    }),
  };
}

const COVARIANCE: CovarianceType[] = ['unknown', 'approximated', 'diagonal-known', 'known'];
const NAV_STATUS = new Map<number, GnssStatus>([[-1, 'no-fix'], [0, 'fix'], [1, 'sbas-fix'], [2, 'gbas-fix']]);

function fromNavSatFix(m: Obj): GnssFix {
  return {
    kind: 'gnss-fix', stamp: stampOf(m), frameId: frameOf(m),
    latitude: num(m.latitude), longitude: num(m.longitude), altitude: num(m.altitude),
    positionCovariance: numbers(m.position_covariance),
    covarianceType: COVARIANCE[num(m.position_covariance_type)] ?? 'unknown',
    status: NAV_STATUS.get(num(obj(m.status).status, NaN)) ?? 'unknown',
  };
}

/** foxglove.LocationFix carries no fix status. */
function fromLocationFix(m: Obj): GnssFix {
  return { ...fromNavSatFix(m), status: 'unknown' };
}

export const robotMappers = {
  'std_msgs/String': fromString,
  'sensor_msgs/JointState': fromRosJointState,
  'foxglove.JointStates': fromFoxgloveJointStates,
  'sensor_msgs/NavSatFix': fromNavSatFix,
  'foxglove.LocationFix': fromLocationFix,
};
