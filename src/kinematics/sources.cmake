target_sources(tiplab_kinematics PRIVATE
  kinematics/bucket_linkage.cpp
  kinematics/cylinder_joint.cpp
  kinematics/excavator_kinematics.cpp
)
