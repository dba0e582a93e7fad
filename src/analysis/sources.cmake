target_sources(tiplab_analysis PRIVATE
  analysis/lift_chart.cpp
  analysis/lift_chart_report.cpp
  analysis/machine_pose.cpp
  analysis/lift_verification.cpp
  analysis/lift_verification_report.cpp
)
