<!-- nao_like: a humanoid with the Aldebaran Nao H25 (V4/V5) published kinematics
     (docs/nao_like.md; paper 000, "Grab a Mug - Object Detection and Grasp Motion Planning
     with the Nao Robot", section IV). Units: metres, kilograms, radians.
     Offsets (Nao H25 documentation, "Links" and "Joints"): NeckOffsetZ 0.1265;
     ShoulderOffsetY 0.098, ShoulderOffsetZ 0.100; UpperArmLength 0.105; ElbowOffsetY 0.015;
     LowerArmLength 0.05595; HandOffsetX 0.05775, HandOffsetZ 0.01231; HipOffsetZ 0.085,
     HipOffsetY 0.050; ThighLength 0.100; TibiaLength 0.1029; FootHeight 0.04519.
     Frames: the torso frame (body "torso": x forward, y left, z up) as Aldebaran's. Every
     arm and head joint sits at its published offset with its published axis and range
     (degrees converted); the right arm mirrors the left (y offsets and roll ranges negated).
     The hand's tip is the site "palm" ("l_palm"), (HandOffsetX, 0, -HandOffsetZ) from the
     wrist joint.
     Masses: Nao's published link masses, rounded (torso 1.05, head 0.61, neck 0.08;
     per arm: shoulder 0.09, upper arm 0.16, elbow 0.06, lower arm 0.08, hand with
     wrist 0.19; per leg 1.18; whole robot 5.26 kg); centres of mass roughly the published
     ones, inertias of simple solids of those masses.
     The torso chain (not a Nao joint; paper 000 Fig. 4's four shoulder positions sit, stand,
     lean left, lean right): body "base" is the pelvis at hip height (standing: the hips
     0.24809 m = FootHeight + TibiaLength + ThighLength above the floor, the feet on it, legs
     fixed in the standing posture); "torso_lift" slides along the base's z (TorsoLift,
     -0.14..0 m, crouching), and "torso" turns about x through the hip centre (TorsoRoll,
     +-0.4 rad, + leans right, - leans left), HipOffsetZ above it. Named poses in robot.json.
     The right hand: three fingers (two on the hand's +z side, a thumb on its -z side, each a
     proximal and a distal link coupled 1:1, splayed 0.4 rad open at q = 0, closing positive
     toward the hand's axis), all driven by ONE motor on ONE fixed tendon over the six finger
     joints (coef 1: each joint gets the motor's torque): a whiffletree, so a finger that is
     stopped stays while the others go on closing. The left hand is a fixed block.
     Collision classes: robot geoms contype=2 conaffinity=1 (they touch the world, not each
     other). Where the robot stands: the base at (0, 0, 0.24809) in W, the feet on the floor
     z = 0 (MuJoCo 2.2's include cannot move an included body). -->
<mujoco model="nao_like">
  <compiler angle="radian" autolimits="true"/>
  <default>
    <joint type="hinge" damping="0.1" armature="0.01" limited="true"/>
    <geom contype="2" conaffinity="1" rgba="0.92 0.92 0.93 1" condim="3" friction="0.8 0.005 0.0001"/>
    <default class="finger">
      <joint damping="0.02" armature="0.0002"/>
      <geom rgba="0.35 0.35 0.4 1" condim="4" friction="1.0 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001"/>
    </default>
  </default>
  <worldbody>
    <body name="base" pos="0 0 0.24809">
      <inertial pos="0 0 -0.01" mass="0.4032" diaginertia="6.0e-4 3.0e-4 6.0e-4"/>
      <geom name="pelvis_geom" type="box" pos="0 0 0" size="0.035 0.075 0.02"/>

    <body name="r_thigh" pos="0 -0.05 0">
      <inertial pos="0.00139 0 -0.05" mass="0.38968" diaginertia="3.5e-4 3.5e-4 1.7e-4"/>
      <geom name="r_thigh_geom" type="capsule" fromto="0 0 -0.012 0 0 -0.088" size="0.03"/>
      <body name="r_tibia" pos="0 0 -0.1">
        <inertial pos="0.00453 0 -0.0495" mass="0.29142" diaginertia="2.6e-4 2.6e-4 9.0e-5"/>
        <geom name="r_tibia_geom" type="capsule" fromto="0 0 -0.012 0 0 -0.088" size="0.028"/>
        <body name="r_foot" pos="0 0 -0.1029">
          <inertial pos="0.025 0 -0.032" mass="0.296" diaginertia="2.0e-4 6.0e-4 7.0e-4"/>
          <geom name="r_foot_geom" type="box" pos="0.02 0 -0.03269" size="0.08 0.045 0.0125"/>
        </body>
      </body>
    </body>

    <body name="l_thigh" pos="0 0.05 0">
      <inertial pos="0.00139 0 -0.05" mass="0.38968" diaginertia="3.5e-4 3.5e-4 1.7e-4"/>
      <geom name="l_thigh_geom" type="capsule" fromto="0 0 -0.012 0 0 -0.088" size="0.03"/>
      <body name="l_tibia" pos="0 0 -0.1">
        <inertial pos="0.00453 0 -0.0495" mass="0.29142" diaginertia="2.6e-4 2.6e-4 9.0e-5"/>
        <geom name="l_tibia_geom" type="capsule" fromto="0 0 -0.012 0 0 -0.088" size="0.028"/>
        <body name="l_foot" pos="0 0 -0.1029">
          <inertial pos="0.025 0 -0.032" mass="0.296" diaginertia="2.0e-4 6.0e-4 7.0e-4"/>
          <geom name="l_foot_geom" type="box" pos="0.02 0 -0.03269" size="0.08 0.045 0.0125"/>
        </body>
      </body>
    </body>
      <body name="torso_lift" pos="0 0 0">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
        <joint name="TorsoLift" type="slide" axis="0 0 1" range="-0.14 0" damping="40" armature="0"/>
        <body name="torso" pos="0 0 0.085">
          <inertial pos="-0.00413 0 0.04342" mass="1.0496" diaginertia="2.98e-3 2.42e-3 1.97e-3"/>
          <joint name="TorsoRoll" axis="1 0 0" pos="0 0 -0.085" range="-0.4 0.4" damping="4"/>
          <geom name="torso_geom" type="box" pos="-0.005 0 0.04" size="0.045 0.06 0.07"/>
      <!-- Head: HeadYaw (z) and HeadPitch (y) at NeckOffsetZ above the torso origin. The stereo pair
           sits in the eye holes, 6 cm apart, optical axes parallel, 40 deg below the head's x axis. -->
      <body name="neck" pos="0 0 0.1265">
        <inertial pos="0 0 -0.0256" mass="0.07842" diaginertia="7.5e-5 7.6e-5 5.5e-6"/>
        <joint name="HeadYaw" axis="0 0 1" range="-2.0856684561332237 2.0856684561332237" damping="0.05"/>
        <geom name="neck_geom" type="cylinder" pos="0 0 -0.012" size="0.018 0.012"/>
        <body name="head" pos="0 0 0">
          <inertial pos="0.0011 0 0.0527" mass="0.60533" diaginertia="9.0e-4 9.0e-4 8.0e-4"/>
          <joint name="HeadPitch" axis="0 1 0" range="-0.6719517620178169 0.5148721293383273" damping="0.05"/>
          <geom name="head_geom" type="sphere" pos="0 0 0.055" size="0.06"/>
          <site name="left_eye_optical" pos="0.055 0.03 0.04" xyaxes="0 -1 0 -0.6427876096865393 0 -0.766044443118978" size="0.003"/>
          <camera name="left_eye_camera" pos="0.055 0.03 0.04" xyaxes="0 -1 0 0.6427876096865393 0 0.766044443118978" fovy="47.64"/>
          <site name="right_eye_optical" pos="0.055 -0.03 0.04" xyaxes="0 -1 0 -0.6427876096865393 0 -0.766044443118978" size="0.003"/>
          <camera name="right_eye_camera" pos="0.055 -0.03 0.04" xyaxes="0 -1 0 0.6427876096865393 0 0.766044443118978" fovy="47.64"/>
        </body>
      </body>

      <!-- Right arm: RShoulderPitch (y), RShoulderRoll (z), RElbowYaw (x), RElbowRoll (z), RWristYaw (x). -->
      <body name="r_shoulder" pos="0 -0.098 0.1">
        <inertial pos="-0.00165 0.02663 0.00014" mass="0.09304" diaginertia="1.2e-4 2.0e-5 1.2e-4"/>
        <joint name="RShoulderPitch" axis="0 1 0" range="-2.0856684561332237 2.0856684561332237"/>
        <geom name="r_shoulder_geom" type="sphere" size="0.022"/>
        <body name="r_bicep" pos="0 0 0">
          <inertial pos="0.02455 -0.00563 0.0033" mass="0.15777" diaginertia="4.0e-5 1.6e-4 1.6e-4"/>
          <joint name="RShoulderRoll" axis="0 0 1" range="-1.3264502315156905 0.3141592653589793"/>
          <geom name="r_bicep_geom" type="capsule" fromto="0.02 -0.002857 0 0.09 -0.012857 0" size="0.022"/>
          <body name="r_elbow" pos="0.105 -0.015 0">
            <inertial pos="-0.02744 0 -0.00014" mass="0.06483" diaginertia="6.0e-6 2.8e-5 2.8e-5"/>
            <joint name="RElbowYaw" axis="1 0 0" range="-2.0856684561332237 2.0856684561332237"/>
            <body name="r_forearm" pos="0 0 0">
              <inertial pos="0.02556 -0.00281 0.00076" mass="0.07761" diaginertia="1.2e-5 3.0e-5 3.0e-5"/>
              <joint name="RElbowRoll" axis="0 0 1" range="0.03490658503988659 1.5446163880149817"/>
              <geom name="r_forearm_geom" type="capsule" fromto="0.015 0 0 0.05 0 0" size="0.02"/>
              <body name="r_wrist" pos="0.05595 0 0">
                <inertial pos="0.025 0 -0.008" mass="0.16533" diaginertia="4.5e-5 7.0e-5 6.5e-5"/>
                <joint name="RWristYaw" axis="1 0 0" range="-1.8238690683340744 1.8238690683340744"/>
                <geom name="r_hand_geom" type="box" pos="0.0225 0 -0.0123" size="0.0225 0.02 0.017"/>
                <site name="palm" pos="0.05775 0 -0.01231" size="0.004" rgba="1 1 0 0.5"/>
                <body name="r_f1_proximal" pos="0.045 0.011 0.00169" quat="0.9800665778412416 0 -0.19866933079506122 0">
                  <inertial pos="0.0125 0 0" mass="0.004" diaginertia="3e-8 2.2e-7 2.2e-7"/>
                  <joint name="r_f1_proximal_joint" class="finger" axis="0 1 0" range="0 1.2"/>
                  <geom name="r_f1_proximal_link" class="finger" type="capsule" fromto="0 0 0 0.025 0 0" size="0.0045"/>
                  <body name="r_f1_distal" pos="0.025 0 0">
                    <inertial pos="0.01 0 0" mass="0.0027" diaginertia="2e-8 1e-7 1e-7"/>
                    <joint name="r_f1_distal_joint" class="finger" axis="0 1 0" range="0 1.0"/>
                    <geom name="r_f1_distal_link" class="finger" type="capsule" fromto="0 0 0 0.02 0 0" size="0.004"/>
                  </body>
                </body>
                <body name="r_f2_proximal" pos="0.045 -0.011 0.00169" quat="0.9800665778412416 0 -0.19866933079506122 0">
                  <inertial pos="0.0125 0 0" mass="0.004" diaginertia="3e-8 2.2e-7 2.2e-7"/>
                  <joint name="r_f2_proximal_joint" class="finger" axis="0 1 0" range="0 1.2"/>
                  <geom name="r_f2_proximal_link" class="finger" type="capsule" fromto="0 0 0 0.025 0 0" size="0.0045"/>
                  <body name="r_f2_distal" pos="0.025 0 0">
                    <inertial pos="0.01 0 0" mass="0.0027" diaginertia="2e-8 1e-7 1e-7"/>
                    <joint name="r_f2_distal_joint" class="finger" axis="0 1 0" range="0 1.0"/>
                    <geom name="r_f2_distal_link" class="finger" type="capsule" fromto="0 0 0 0.02 0 0" size="0.004"/>
                  </body>
                </body>
                <body name="r_thumb_proximal" pos="0.045 0 -0.02631" quat="0.9800665778412416 0 0.19866933079506122 0">
                  <inertial pos="0.0125 0 0" mass="0.004" diaginertia="3e-8 2.2e-7 2.2e-7"/>
                  <joint name="r_thumb_proximal_joint" class="finger" axis="0 -1 0" range="0 1.2"/>
                  <geom name="r_thumb_proximal_link" class="finger" type="capsule" fromto="0 0 0 0.025 0 0" size="0.0045"/>
                  <body name="r_thumb_distal" pos="0.025 0 0">
                    <inertial pos="0.01 0 0" mass="0.0027" diaginertia="2e-8 1e-7 1e-7"/>
                    <joint name="r_thumb_distal_joint" class="finger" axis="0 -1 0" range="0 1.0"/>
                    <geom name="r_thumb_distal_link" class="finger" type="capsule" fromto="0 0 0 0.02 0 0" size="0.004"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- Left arm: LShoulderPitch (y), LShoulderRoll (z), LElbowYaw (x), LElbowRoll (z), LWristYaw (x). -->
      <body name="l_shoulder" pos="0 0.098 0.1">
        <inertial pos="-0.00165 -0.02663 0.00014" mass="0.09304" diaginertia="1.2e-4 2.0e-5 1.2e-4"/>
        <joint name="LShoulderPitch" axis="0 1 0" range="-2.0856684561332237 2.0856684561332237"/>
        <geom name="l_shoulder_geom" type="sphere" size="0.022"/>
        <body name="l_bicep" pos="0 0 0">
          <inertial pos="0.02455 0.00563 0.0033" mass="0.15777" diaginertia="4.0e-5 1.6e-4 1.6e-4"/>
          <joint name="LShoulderRoll" axis="0 0 1" range="-0.3141592653589793 1.3264502315156905"/>
          <geom name="l_bicep_geom" type="capsule" fromto="0.02 0.002857 0 0.09 0.012857 0" size="0.022"/>
          <body name="l_elbow" pos="0.105 0.015 0">
            <inertial pos="-0.02744 0 -0.00014" mass="0.06483" diaginertia="6.0e-6 2.8e-5 2.8e-5"/>
            <joint name="LElbowYaw" axis="1 0 0" range="-2.0856684561332237 2.0856684561332237"/>
            <body name="l_forearm" pos="0 0 0">
              <inertial pos="0.02556 0.00281 0.00076" mass="0.07761" diaginertia="1.2e-5 3.0e-5 3.0e-5"/>
              <joint name="LElbowRoll" axis="0 0 1" range="-1.5446163880149817 -0.03490658503988659"/>
              <geom name="l_forearm_geom" type="capsule" fromto="0.015 0 0 0.05 0 0" size="0.02"/>
              <body name="l_wrist" pos="0.05595 0 0">
                <inertial pos="0.025 0 -0.008" mass="0.18533" diaginertia="4.5e-5 7.0e-5 6.5e-5"/>
                <joint name="LWristYaw" axis="1 0 0" range="-1.8238690683340744 1.8238690683340744"/>
                <geom name="l_hand_geom" type="box" pos="0.0225 0 -0.0123" size="0.0225 0.02 0.017"/>
                <site name="l_palm" pos="0.05775 0 -0.01231" size="0.004" rgba="1 1 0 0.5"/>
                <!-- The held arm's hand: its fingers as one fixed block (a second hand is not simulated). -->
                <geom name="l_fingers_geom" type="box" pos="0.0575 0 -0.0123" size="0.0125 0.018 0.014"/>
              </body>
            </body>
          </body>
        </body>
      </body>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>
    <joint name="r_f1_coupling" joint1="r_f1_distal_joint" joint2="r_f1_proximal_joint" polycoef="0 1 0 0 0" solref="0.004 1"/>
    <joint name="r_f2_coupling" joint1="r_f2_distal_joint" joint2="r_f2_proximal_joint" polycoef="0 1 0 0 0" solref="0.004 1"/>
    <joint name="r_thumb_coupling" joint1="r_thumb_distal_joint" joint2="r_thumb_proximal_joint" polycoef="0 1 0 0 0" solref="0.004 1"/>
  </equality>
  <tendon>
    <!-- The hand's one tendon over all six finger joints: the motor's tension is each joint's torque. -->
    <fixed name="r_hand_tendon">
      <joint joint="r_f1_proximal_joint" coef="1"/>
      <joint joint="r_f1_distal_joint" coef="1"/>
      <joint joint="r_f2_proximal_joint" coef="1"/>
      <joint joint="r_f2_distal_joint" coef="1"/>
      <joint joint="r_thumb_proximal_joint" coef="1"/>
      <joint joint="r_thumb_distal_joint" coef="1"/>
    </fixed>
  </tendon>
  <actuator>
    <position name="TorsoLift_servo" joint="TorsoLift" kp="3000" forcerange="-80 80"/>
    <position name="TorsoRoll_servo" joint="TorsoRoll" kp="300" forcerange="-40 40"/>
    <position name="HeadYaw_servo" joint="HeadYaw" kp="8" forcerange="-2 2"/>
    <position name="HeadPitch_servo" joint="HeadPitch" kp="8" forcerange="-2 2"/>
    <motor name="RShoulderPitch_motor" joint="RShoulderPitch" ctrlrange="-2.5 2.5"/>
    <motor name="RShoulderRoll_motor" joint="RShoulderRoll" ctrlrange="-2.5 2.5"/>
    <motor name="RElbowYaw_motor" joint="RElbowYaw" ctrlrange="-2.5 2.5"/>
    <motor name="RElbowRoll_motor" joint="RElbowRoll" ctrlrange="-2.5 2.5"/>
    <motor name="RWristYaw_motor" joint="RWristYaw" ctrlrange="-0.6 0.6"/>
    <position name="LShoulderPitch_servo" joint="LShoulderPitch" kp="20" forcerange="-2.5 2.5"/>
    <position name="LShoulderRoll_servo" joint="LShoulderRoll" kp="20" forcerange="-2.5 2.5"/>
    <position name="LElbowYaw_servo" joint="LElbowYaw" kp="20" forcerange="-2.5 2.5"/>
    <position name="LElbowRoll_servo" joint="LElbowRoll" kp="20" forcerange="-2.5 2.5"/>
    <position name="LWristYaw_servo" joint="LWristYaw" kp="20" forcerange="-0.6 0.6"/>
    <motor name="r_hand_motor" tendon="r_hand_tendon" ctrlrange="-0.2 0.2"/>
  </actuator>
</mujoco>
