// DDS types and topics the host publishes and receives, described once here. tools/protogen writes
// the IDL (compiled by Cyclone's idlc) from these tables. Sizes come from the CAN definition.
#pragma once
#include <cstddef>
#include <cstdint>

#include "skinwbc/proto/messages.hpp"
#include "skinwbc/proto/limits.hpp"

namespace skinwbc::proto::idl {

enum class Type : std::uint8_t { boolean, octet, int16, uint16, int32, uint32, int64, uint64, float64, string, structure };

struct Member {
  const char* name;
  Type type;
  const char* struct_name = nullptr;  // Type::structure
  std::uint16_t array = 0;            // fixed array length (0 = scalar)
  std::uint16_t sequence = 0;         // bounded sequence (0 = not a sequence)
  std::uint16_t string_bound = 0;     // Type::string
  bool key = false;
  const char* doc = "";
};

struct Struct {
  const char* name;
  const Member* members;
  std::size_t count;
  const char* topic;  // DDS topic name, nullptr for nested types
  const char* ros2;   // closest ROS 2 type and how close it is
  const char* doc;
};

inline constexpr std::uint16_t kNameBound = 32;
inline constexpr std::uint16_t kFrameIdBound = 64;
inline constexpr std::uint16_t kMaxJoints = 64;
inline constexpr std::uint16_t kMaxContacts = kContactsOnWire;
inline constexpr std::uint16_t kMaxContactTaxels = 384;
inline constexpr std::uint16_t kMaxTaskDim = 12;
inline constexpr std::uint16_t kMaxTasks = 16;

inline constexpr Member kTime[] = {{"sec", Type::int32}, {"nanosec", Type::uint32}};
inline constexpr Member kHeader[] = {{"stamp", Type::structure, "Time"}, {"frame_id", Type::string, nullptr, 0, 0, kFrameIdBound}};
inline constexpr Member kVector3[] = {{"x", Type::float64}, {"y", Type::float64}, {"z", Type::float64}};
inline constexpr Member kWrench[] = {{"force", Type::structure, "Vector3", 0, 0, 0, false, "N"},
                                     {"torque", Type::structure, "Vector3", 0, 0, 0, false, "N m"}};
inline constexpr Member kSkinTriangle[] = {
    {"triangle", Type::octet},
    {"taxels", Type::octet, nullptr, static_cast<std::uint16_t>(kTaxelsPerTriangle), 0, 0, false, "0 untouched .. 255"},
    {"out_of_range", Type::uint16, nullptr, 0, 0, 0, false, "bit i: taxel i"},
    {"errors", Type::octet, nullptr, 0, 0, 0, false, "bit 0 not connected, bit 1 no ack"}};
inline constexpr Member kSkinSample[] = {
    {"header", Type::structure, "Header"},
    {"bus", Type::octet, nullptr, 0, 0, 0, true},
    {"board", Type::octet, nullptr, 0, 0, 0, true, "CAN address"},
    {"triangles", Type::structure, "SkinTriangle", 0, static_cast<std::uint16_t>(kTrianglesPerBoard)},
    {"sync_cycle", Type::uint32, nullptr, 0, 0, 0, false, "lock step: the SYNC cycle the sample answers; 0 free-running"}};
inline constexpr Member kFtWrench[] = {
    {"header", Type::structure, "Header"},
    {"wrench", Type::structure, "Wrench", 0, 0, 0, false, "SI units, sensor frame"},
    {"sensor", Type::string, nullptr, 0, 0, kNameBound, true},
    {"board", Type::octet},
    {"raw_q15", Type::int16, nullptr, static_cast<std::uint16_t>(kFtChannels), 0, 0, false, "as sent, Q15 of full scale"},
    {"saturated", Type::octet, nullptr, 0, 0, 0, false, "bit i: axis i"},
    {"seq", Type::uint32},
    {"lost", Type::uint32, nullptr, 0, 0, 0, false, "samples lost so far"},
    {"sync_cycle", Type::uint32, nullptr, 0, 0, 0, false, "lock step: the SYNC cycle the sample answers; 0 free-running"}};
inline constexpr Member kJointState[] = {{"header", Type::structure, "Header"},
                                         {"name", Type::string, nullptr, 0, kMaxJoints, kNameBound},
                                         {"position", Type::float64, nullptr, 0, kMaxJoints, 0, false, "rad"},
                                         {"velocity", Type::float64, nullptr, 0, kMaxJoints, 0, false, "rad/s"},
                                         {"effort", Type::float64, nullptr, 0, kMaxJoints, 0, false, "N m"}};
inline constexpr Member kTorqueCommand[] = {{"header", Type::structure, "Header"},
                                            {"seq", Type::uint32},
                                            {"name", Type::string, nullptr, 0, kMaxJoints, kNameBound},
                                            {"effort", Type::float64, nullptr, 0, kMaxJoints, 0, false, "N m"}};
inline constexpr Member kContact[] = {{"link", Type::string, nullptr, 0, 0, kNameBound},
                                      {"cop", Type::structure, "Vector3", 0, 0, 0, false, "centre of pressure, link frame, m"},
                                      {"normal", Type::structure, "Vector3", 0, 0, 0, false, "unit, link frame"},
                                      {"wrench", Type::structure, "Wrench", 0, 0, 0, false, "at the CoP, world orientation"},
                                      {"pressure", Type::float64, nullptr, 0, 0, 0, false, "mean taxel activation"},
                                      {"type", Type::octet, nullptr, 0, 0, 0, false, "0 wrench, 1 pure force, 2 force module"},
                                      {"taxel_ids", Type::uint16, nullptr, 0, kMaxContactTaxels}};
inline constexpr Member kContactList[] = {{"header", Type::structure, "Header"}, {"contacts", Type::structure, "Contact", 0, kMaxContacts}};
inline constexpr Member kTaskStatus[] = {{"name", Type::string, nullptr, 0, 0, kNameBound},
                                         {"enabled", Type::octet},
                                         {"error", Type::float64, nullptr, 0, 0, 0, false, "|x_r - x|, m or rad"}};
inline constexpr Member kControllerStatus[] = {
    {"header", Type::structure, "Header"},
    {"mode", Type::octet, nullptr, 0, 0, 0, false, "0 idle, 1 running, 2 safe"},
    {"cycles", Type::uint64},
    {"overruns", Type::uint32},
    {"missed_cycles", Type::uint32},
    {"wake_latency_us", Type::float64, nullptr, 4, 0, 0, false, "min, median, p99, max"},
    {"compute_us", Type::float64, nullptr, 4, 0, 0, false, "min, median, p99, max"},
    {"rejected_references", Type::uint32},
    {"message", Type::string, nullptr, 0, 0, 128},
    {"read_us", Type::float64, nullptr, 4, 0, 0, false, "lock step: SYNC to the last answer; min, median, p99, max"},
    {"stale_mask", Type::uint32, nullptr, 0, 0, 0, false, "bit per source: F/T sensors, then motor boards"},
    {"limited", Type::uint64, nullptr, 0, 0, 0, false, "torques clamped or rate limited so far"},
    {"accepted_references", Type::uint32},
    {"tasks", Type::structure, "TaskStatus", 0, kMaxTasks},
    {"qp_fallbacks_infeasible", Type::uint64, nullptr, 0, 0, 0, false, "floating base: QP steps infeasible, the equality law used"},
    {"qp_fallbacks_too_large", Type::uint64, nullptr, 0, 0, 0, false, "floating base: QP steps past the QP's size, the equality law used"},
    {"timing", Type::octet, nullptr, 0, 0, 0, false,
     "0 periodic (wake-up, overruns of the period); 1 lock step, SYNC master; 2 lock step, following (no period: read is the wait for the boards)"}};
inline constexpr Member kTaskReference[] = {{"header", Type::structure, "Header"},
                                            {"task", Type::string, nullptr, 0, 0, kNameBound, true},
                                            {"action", Type::octet, nullptr, 0, 0, 0, false, "0 set, 1 enable, 2 disable"},
                                            {"position", Type::float64, nullptr, 0, kMaxTaskDim, 0, false, "x_r"},
                                            {"velocity", Type::float64, nullptr, 0, kMaxTaskDim, 0, false, "xdot_r"},
                                            {"acceleration", Type::float64, nullptr, 0, kMaxTaskDim, 0, false, "xddot_r"},
                                            {"kp", Type::float64, nullptr, 0, kMaxTaskDim},
                                            {"kd", Type::float64, nullptr, 0, kMaxTaskDim},
                                            {"weight", Type::float64}};

template <std::size_t N>
constexpr std::size_t count_of(const Member (&)[N]) {
  return N;
}

#define SKINWBC_IDL(Name, Table, Topic, Ros, Doc) \
  Struct { Name, Table, count_of(Table), Topic, Ros, Doc }
inline constexpr Struct kStructs[] = {
    SKINWBC_IDL("Time", kTime, nullptr, "builtin_interfaces/Time: the same fields; not the same type name, so ROS 2 cannot read it yet",
                "Seconds and nanoseconds."),
    SKINWBC_IDL("Header", kHeader, nullptr, "std_msgs/Header: the same fields, frame_id bounded; another type name", "Stamp and frame."),
    SKINWBC_IDL("Vector3", kVector3, nullptr, "geometry_msgs/Vector3: the same fields; another type name", ""),
    SKINWBC_IDL("Wrench", kWrench, nullptr, "geometry_msgs/Wrench: the same fields; another type name", ""),
    SKINWBC_IDL("SkinTriangle", kSkinTriangle, nullptr, "none", "One triangle module: 12 taxels."),
    SKINWBC_IDL("SkinSample", kSkinSample, "skinwbc/skin", "none", "All triangles of one skin board, one period."),
    SKINWBC_IDL("FtWrench", kFtWrench, "skinwbc/ft",
                "geometry_msgs/WrenchStamped: its two members first, raw, saturation, loss and the SYNC appended; another type name",
                "One F/T sensor sample."),
    SKINWBC_IDL("JointState", kJointState, "skinwbc/joint_state", "sensor_msgs/JointState: the same fields, sequences bounded; another type name",
                "Measured joint state."),
    SKINWBC_IDL("TorqueCommand", kTorqueCommand, "skinwbc/torque_command", "none (names and effort follow sensor_msgs/JointState)",
                "Joint torques sent to the motor boards."),
    SKINWBC_IDL("Contact", kContact, nullptr, "none", "One estimated contact."),
    SKINWBC_IDL("ContactList", kContactList, "skinwbc/contacts", "none", "Contacts from the skin with their wrenches."),
    SKINWBC_IDL("TaskStatus", kTaskStatus, nullptr, "none", "One task of the controller."),
    SKINWBC_IDL("ControllerStatus", kControllerStatus, "skinwbc/controller_status", "none", "Mode and loop statistics of the controller."),
    SKINWBC_IDL("TaskReference", kTaskReference, "skinwbc/task_reference", "none", "Set points, gains, enable/disable of a task (in)."),
};
#undef SKINWBC_IDL

inline constexpr const char* kModule = "skinwbc";
inline constexpr const char* kSubModule = "msg";

}  // namespace skinwbc::proto::idl
