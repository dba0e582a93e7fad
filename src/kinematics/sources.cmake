target_sources(tiplab PRIVATE
  kinematics/bucket_linkage.cpp
  kinematics/cylinder_joint.cpp
  kinematics/excavator_kinematics.cpp
)
