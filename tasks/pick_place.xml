<!-- Paper 002's pick-and-place: find the objects of the robot's object library
     by stereo, look at the item with the hand camera for its orientation, pick
     it up, carry it over the obstacle on the paper's spline (eq. 8-15) and set
     it down on the target. The roles are the ports item, obstacle and target,
     which name objects of the library (models/objects/pick_place_items.json);
     eval scores the task by the roles its ComputeGrasp, CarryOver and Place
     name. Dialect: BehaviorTree.CPP v4. -->
<root BTCPP_format="4" main_tree_to_execute="PickPlace">
  <BehaviorTree ID="PickPlace">
    <Sequence name="pick_place">
      <LoadCalibration/>
      <Perceive attempts="3"/>
      <InspectObject item="red_box" height_m="0.30"/>
      <ComputeGrasp item="red_box" place_on="green_pad" grasp_height_m="0.038" pregrasp_height_m="0.12"/>
      <Approach speed_mps="0.25" descend_speed_mps="0.06"/>
      <Grasp force_N="15" timeout_s="2"/>
      <Lift height_m="0.06"/>
      <CarryOver item="red_box" obstacle="blue_block" target="green_pad" k1="1.0" k2="0.6" duration_s="4" min_clearance_m="0.02"/>
      <Place item="red_box" target="green_pad" gap_m="0.002"/>
      <Release timeout_s="2"/>
      <Retreat height_m="0.12" settle_s="0.5"/>
    </Sequence>
  </BehaviorTree>
</root>
