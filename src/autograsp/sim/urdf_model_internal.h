#pragma once
/// Private to sim/: how the sim compiles a scene whose robot package gives its
/// model as URDF. MuJoCo 2.2 compiles URDF (mj_loadXML), but a URDF has no
/// actuators and MuJoCo's import drops collision names, and an MJCF scene can
/// only <include> MJCF. So the sim lets MuJoCo compile the URDF alone, saves
/// that as MJCF, adds what the URDF says but MuJoCo's import drops (the
/// <transmission> motors and the <collision> names, both as the stack's
/// RobotModel read them), and gives MuJoCo that text in place of the scene's
/// <include> of the URDF file. Only sim_world_create.cc includes this.
#include <mujoco/mujoco.h>

#include <string>

#include "autograsp/common/status.h"
#include "autograsp/robot/robot_model.h"

namespace autograsp::sim::internal {

/// The MJCF of a URDF robot model: MuJoCo's own compile of `robot.source_path()`
/// (its <compiler> extension applied), saved as MJCF, keeping <compiler>,
/// <asset>, <worldbody>, <contact> and <equality>; its collision geoms named as
/// robot.geoms() (in link order, visual geoms skipped) and one <motor> per
/// actuator of `robot` (joint, gear, ctrlrange). kInvalidInput naming the file
/// when MuJoCo cannot compile it; kInternal when MuJoCo's bodies or geoms do not
/// match the robot model's (a reader bug). Serialized: MuJoCo's "last model"
/// (mj_saveLastXML) is process-wide, so no other thread may load a model
/// during the call.
Result<std::string> UrdfToMjcf(const robot::RobotModel& robot);

/// Loads the scene MJCF at `mjcf_path` with MuJoCo. When `robot` is URDF, the
/// scene's <include file=".../NAME.urdf"> is served UrdfToMjcf(robot) through a
/// virtual file (MuJoCo matches virtual files by base name). Non-empty
/// `extra_bodies` (MJCF <body> elements) go at the end of the scene's
/// <worldbody>: the scene file's text with them is served as a virtual file of
/// its own name. The caller owns the model (mj_deleteModel). Errors as
/// UrdfToMjcf, and kInvalidInput with MuJoCo's message when the scene does not
/// compile or has no </worldbody>.
Result<mjModel*> LoadSceneModel(const std::string& mjcf_path, const robot::RobotModel& robot,
                                const std::string& extra_bodies = "");

}  // namespace autograsp::sim::internal
