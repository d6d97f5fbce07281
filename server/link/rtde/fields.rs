//! The RTDE field table: the type of every output and input field a UR controller knows
//! (`shared/ur5-facts.md` §3.4, from URCL's `data_package.cpp`), registers included. A setup
//! request naming anything else is answered `NOT_FOUND`.

use super::codec::DataType;

/// `prefix` followed by a number in `range` written as UR writes it (decimal digits, no
/// leading zero), e.g. `output_double_register_` 0..48.
fn register(name: &str, prefix: &str, range: std::ops::Range<u32>) -> bool {
    let Some(n) = name.strip_prefix(prefix) else {
        return false;
    };
    let canonical = !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()) && (n == "0" || !n.starts_with('0'));
    canonical && n.parse::<u32>().is_ok_and(|n| range.contains(&n))
}

/// The type of output field `name` (controller → client), if the controller has it.
pub fn output_type(name: &str) -> Option<DataType> {
    use DataType::*;
    Some(match name {
        "timestamp"
        | "actual_execution_time"
        | "target_execution_time"
        | "speed_scaling"
        | "target_speed_fraction"
        | "actual_momentum"
        | "actual_main_voltage"
        | "actual_robot_voltage"
        | "actual_robot_current"
        | "standard_analog_input0"
        | "standard_analog_input1"
        | "standard_analog_output0"
        | "standard_analog_output1"
        | "io_current"
        | "payload"
        | "tool_analog_input0"
        | "tool_analog_input1"
        | "tool_output_current"
        | "tool_temperature"
        | "tcp_force_scalar"
        | "joint_position_deviation_ratio"
        | "collision_detection_ratio"
        | "euromap67_24V_voltage"
        | "euromap67_24V_current"
        | "actual_robot_energy_consumed"
        | "actual_robot_braking_energy_dissipated" => Double,
        "target_q"
        | "target_qd"
        | "target_qdd"
        | "target_current"
        | "target_moment"
        | "actual_q"
        | "actual_qd"
        | "actual_current"
        | "actual_current_window"
        | "actual_current_as_torque"
        | "joint_control_output"
        | "actual_TCP_pose"
        | "actual_TCP_speed"
        | "actual_TCP_force"
        | "target_TCP_pose"
        | "target_TCP_speed"
        | "tcp_offset"
        | "actual_TCP_acceleration"
        | "target_TCP_acceleration"
        | "joint_temperatures"
        | "actual_joint_voltage"
        | "ft_raw_wrench"
        | "wrench_calc_from_currents"
        | "payload_inertia"
        | "target_base_acceleration"
        | "target_base_wrench" => Vector6d,
        "actual_tool_accelerometer" | "elbow_position" | "elbow_velocity" | "payload_cog" | "target_gravity" => {
            Vector3d
        }
        "joint_mode" => Vector6Int32,
        "robot_mode"
        | "safety_mode"
        | "safety_status"
        | "tool_output_voltage"
        | "encoder0_raw"
        | "encoder1_raw"
        | "time_scale_source" => Int32,
        "runtime_state"
        | "robot_status_bits"
        | "safety_status_bits"
        | "analog_io_types"
        | "tool_mode"
        | "tool_analog_input_types"
        | "euromap67_input_bits"
        | "euromap67_output_bits"
        | "script_control_line"
        | "output_bit_registers0_to_31"
        | "output_bit_registers32_to_63" => Uint32,
        "actual_digital_input_bits"
        | "actual_digital_output_bits"
        | "actual_configurable_digital_input_bits"
        | "actual_configurable_digital_output_bits"
        | "control_step" => Uint64,
        "tool_output_mode" | "tool_digital_output0_mode" | "tool_digital_output1_mode" => Uint8,
        _ if register(name, "output_double_register_", 0..48) => Double,
        _ if register(name, "output_int_register_", 0..48) => Int32,
        _ if register(name, "output_bit_register_", 64..128) => Bool,
        _ => return None,
    })
}

/// The type of input field `name` (client → controller), if the controller has it.
pub fn input_type(name: &str) -> Option<DataType> {
    use DataType::*;
    Some(match name {
        "speed_slider_mask" | "input_bit_registers0_to_31" | "input_bit_registers32_to_63" => Uint32,
        "speed_slider_fraction" | "standard_analog_output_0" | "standard_analog_output_1" => Double,
        "standard_digital_output"
        | "standard_digital_output_mask"
        | "configurable_digital_output"
        | "configurable_digital_output_mask"
        | "tool_digital_output"
        | "tool_digital_output_mask"
        | "standard_analog_output_mask"
        | "standard_analog_output_type" => Uint8,
        "external_force_torque" => Vector6d,
        _ if register(name, "input_double_register_", 0..48) => Double,
        _ if register(name, "input_int_register_", 0..48) => Int32,
        _ if register(name, "input_bit_register_", 64..128) => Bool,
        _ => return None,
    })
}
