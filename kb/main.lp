% situ -- the knowledge base's entry point: #include lines and #show, nothing else.
%   python -m clingodl kb/main.lp <facts.lp>     (see README.md)
#include "inputs.lp".
#include "domain/lanes.lp".
#include "domain/scene.lp".
#include "domain/order.lp".
#include "domain/spatial.lp".
#include "domain/gaps.lp".
#include "domain/free_space.lp".
#include "ec/core.lp".
#include "ec/epistemic.lp".
#include "ec/gaze_events.lp".
#include "ec/mirrors.lp".
#include "ec/gaze_targets.lp".
#include "tasks/takeover.lp".
#include "tasks/lane_change.lp".
#include "tasks/awareness.lp".
#include "tasks/explain.lp".
#include "tasks/sagat.lp".

#show.
#show at/7.
#show vehicle/3.
#show rel_long/4.
#show rel_lane/4.
#show rel_order/4.
#show gap/3.
#show gap_size/4.
#show gap_lane/4.
#show free/4.
#show occurs_at/3.
#show holds_at/4.
#show value_unit/3.
#show possible/3.
#show keep_speed/3.
#show divergence/4.
#show score/3.
#show relevant/2.
#show vehicle_status/3.
#show attention_target/2.
#show ego_lane_change/5.
#show because/4.
#show detail/6.
#show sagat/5.
#show gaze_target/2.
