# The ground truth as plain data (no Simbody): the record of one output time and the tip-over
# events found over records. dynamics/ measures the records; sensors/ and the metrics read them.
target_sources(tiplab_truth PRIVATE
  truth/tip_events.cpp
)
