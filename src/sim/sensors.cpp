#include "sim/sensors.hpp"

#include <stdexcept>

#include "sim/mjcf_names.hpp"

namespace bimanip::sim {

ArmSensorIds find_arm_sensors(const mjModel* m, effector::Arm arm) {
  ArmSensorIds ids;
  const int force = mj_name2id(m, mjOBJ_SENSOR, names::force_sensor(arm).c_str());
  const int torque = mj_name2id(m, mjOBJ_SENSOR, names::torque_sensor(arm).c_str());
  if (force < 0 || torque < 0)
    throw std::logic_error("cell MJCF lacks the wrist sensors of " + names::arm(arm));
  ids.force_adr = m->sensor_adr[force];
  ids.torque_adr = m->sensor_adr[torque];
  for (int k = 0; k < 2; ++k)
    for (int f = 0; f < 2; ++f) {
      const std::string name = names::pad(arm, k, f);
      ids.pad_geoms[k][f] = mj_name2id(m, mjOBJ_GEOM, name.c_str());
      if (ids.pad_geoms[k][f] < 0) throw std::logic_error("cell MJCF lacks " + name);
    }
  return ids;
}

effector::Wrench wrist_wrench(const mjData* d, const ArmSensorIds& ids) {
  // MuJoCo reports the wrench the parent (arm) exerts on the child (gripper); the tool side's
  // action on the sensor is its opposite.
  effector::Wrench w;
  for (int i = 0; i < 3; ++i) {
    w.force[i] = -d->sensordata[ids.force_adr + i];
    w.torque[i] = -d->sensordata[ids.torque_adr + i];
  }
  return w;
}

void read_tactile(const mjModel* m, const mjData* d, const ArmSensorIds& ids,
                  effector::GripperState& out) {
  out.jaw_contact = {false, false};
  out.jaw_normal_force_n = {0.0, 0.0};
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    for (int k = 0; k < 2; ++k) {
      const auto on = [&](int g) { return g == ids.pad_geoms[k][0] || g == ids.pad_geoms[k][1]; };
      if (!on(con.geom1) && !on(con.geom2)) continue;
      mjtNum f[6];
      mj_contactForce(m, d, c, f);
      out.jaw_contact[k] = true;
      out.jaw_normal_force_n[k] += f[0];
    }
  }
}

void ForceTorqueNoise::apply(effector::Wrench& w) {
  std::normal_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 3; ++i) {
    w.force[i] += fault_.force_bias_n[i] +
                  (fault_.force_noise_n > 0 ? fault_.force_noise_n * unit(rng_) : 0.0);
    w.torque[i] += fault_.torque_bias_nm[i] +
                   (fault_.torque_noise_nm > 0 ? fault_.torque_noise_nm * unit(rng_) : 0.0);
  }
}

}  // namespace bimanip::sim
