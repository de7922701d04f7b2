#pragma once
// Every representation the kernel defines.
#include "csf/model/behavior.hpp"
#include "csf/model/game_state.hpp"
#include "csf/model/geometry.hpp"
#include "csf/model/localization.hpp"
#include "csf/model/motion.hpp"
#include "csf/model/role.hpp"
#include "csf/model/sensors.hpp"
#include "csf/model/team_message.hpp"
#include "csf/model/tracked_object.hpp"
#include "csf/model/world_model.hpp"
