//! The RTDE codec against the byte examples of `shared/ur5-facts.md` §3.2, round trips of every
//! package and data type, streaming, the field table (ur_rtde's default recipe included), and
//! malformed input: errors, never panics.

use rand::Rng;
use shared_control::link::rtde::codec::{CodecError, MAX_NAMES_LEN, split_names};
use shared_control::link::rtde::fields::{input_type, output_type};
use shared_control::link::rtde::{DataType, Direction, MessageLevel, Package, Recipe, Value, decode};

use crate::common::rng;

fn hex(text: &str) -> Vec<u8> {
    let digits: String = text.chars().filter(|c| c.is_ascii_hexdigit()).collect();
    (0..digits.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&digits[i..i + 2], 16).expect("hex"))
        .collect()
}

fn round_trip(p: Package, direction: Direction) {
    let bytes = p.encode().expect("encodes");
    let (back, used) = decode(&bytes, direction).expect("decodes");
    assert_eq!(used, bytes.len());
    assert_eq!(back, p);
}

#[test]
fn byte_examples_of_the_protocol_match() {
    let to = Direction::ToController;
    let from = Direction::FromController;
    assert_eq!(
        Package::RequestProtocolVersion { version: 2 }.encode(),
        Ok(hex("00 05 56 00 02"))
    );
    assert_eq!(
        Package::ProtocolVersionReply { accepted: true }.encode(),
        Ok(hex("00 04 56 01"))
    );
    assert_eq!(Package::GetUrcontrolVersion.encode(), Ok(hex("00 03 76")));
    let version = Package::UrcontrolVersion {
        major: 3,
        minor: 15,
        bugfix: 7,
        build: 106_331,
    };
    assert_eq!(
        version.encode(),
        Ok(hex("00 13 76 00000003 0000000f 00000007 00019f5b"))
    );
    let setup = Package::SetupOutputs {
        frequency: 125.0,
        names: vec!["timestamp".into(), "actual_q".into()],
    };
    let bytes = setup.encode().expect("encodes");
    assert_eq!(&bytes[..11], &hex("00 1d 4f 405f400000000000")[..]);
    assert_eq!(&bytes[11..], b"timestamp,actual_q");
    let reply = Package::SetupOutputsReply {
        recipe_id: 1,
        types: vec!["DOUBLE".into(), "VECTOR6D".into()],
    };
    let mut expected = hex("00 13 4f 01");
    expected.extend(b"DOUBLE,VECTOR6D");
    assert_eq!(reply.encode(), Ok(expected));
    assert_eq!(Package::Start.encode(), Ok(hex("00 03 53")));
    assert_eq!(
        decode(&hex("00 04 53 01"), from),
        Ok((Package::StartReply { accepted: true }, 4))
    );
    // ur_rtde joins names with a trailing comma: the empty token is dropped.
    let mut trailing = hex("00 00 4f 405f400000000000");
    trailing.extend(b"timestamp,actual_q,");
    let size = trailing.len() as u16;
    trailing[..2].copy_from_slice(&size.to_be_bytes());
    let (p, _) = decode(&trailing, to).expect("decodes");
    assert_eq!(p, setup);
    assert_eq!(split_names("a,,b,"), vec!["a".to_owned(), "b".to_owned()]);
}

#[test]
fn every_package_round_trips_in_its_direction() {
    use Direction::{FromController as From, ToController as To};
    round_trip(Package::RequestProtocolVersion { version: 2 }, To);
    round_trip(Package::ProtocolVersionReply { accepted: false }, From);
    round_trip(Package::GetUrcontrolVersion, To);
    round_trip(
        Package::UrcontrolVersion {
            major: 5,
            minor: 11,
            bugfix: 1,
            build: 108_318,
        },
        From,
    );
    for direction in [To, From] {
        round_trip(
            Package::TextMessage {
                message: "Protective stop: C153A1".into(),
                source: "Controller".into(),
                level: MessageLevel::Warning,
            },
            direction,
        );
    }
    round_trip(
        Package::SetupOutputs {
            frequency: 500.0,
            names: vec!["actual_q".into(), "robot_mode".into()],
        },
        To,
    );
    round_trip(
        Package::SetupOutputsReply {
            recipe_id: 1,
            types: vec!["VECTOR6D".into(), "NOT_FOUND".into()],
        },
        From,
    );
    round_trip(
        Package::SetupInputs {
            names: vec!["input_double_register_24".into()],
        },
        To,
    );
    round_trip(
        Package::SetupInputsReply {
            recipe_id: 2,
            types: vec!["IN_USE".into()],
        },
        From,
    );
    round_trip(Package::Start, To);
    round_trip(Package::Pause, To);
    round_trip(Package::PauseReply { accepted: true }, From);
    round_trip(
        Package::DataPackage {
            recipe_id: 3,
            payload: vec![1, 2, 3],
        },
        To,
    );
}

#[test]
fn data_packages_carry_every_type_through_a_recipe() {
    let values = vec![
        Value::Bool(true),
        Value::Uint8(200),
        Value::Uint32(4_000_000_000),
        Value::Uint64(u64::MAX - 1),
        Value::Int32(-7),
        Value::Double(-1.25e-3),
        Value::Vector3d([0.1, -0.2, 9.81]),
        Value::Vector6d([1.0, 2.0, 3.0, -4.0, 5.5, -6.25]),
        Value::Vector6Int32([-1, 0, 1, 2, 3, i32::MIN]),
        Value::Vector6Uint32([0, 1, 2, 3, 4, u32::MAX]),
    ];
    let names: Vec<String> = DataType::ALL.iter().map(|t| t.name().to_owned()).collect();
    let recipe = Recipe::from_type_names(1, &names).expect("known types");
    assert_eq!(recipe.payload_len(), 1 + 1 + 4 + 8 + 4 + 8 + 24 + 48 + 24 + 24);
    let package = recipe.encode(&values).expect("matches the recipe");
    let bytes = package.encode().expect("encodes");
    let (back, _) = decode(&bytes, Direction::FromController).expect("decodes");
    let Package::DataPackage { recipe_id, payload } = back else {
        panic!("a data package");
    };
    assert_eq!(recipe_id, 1);
    assert_eq!(recipe.decode(&payload), Ok(values.clone()));

    // Wrong types, counts and lengths are errors that say which.
    let mut wrong = values.clone();
    wrong[4] = Value::Double(1.0);
    assert_eq!(
        recipe.encode(&wrong),
        Err(CodecError::ValueType {
            field: 4,
            expected: "INT32",
            found: "DOUBLE"
        })
    );
    assert!(matches!(
        recipe.encode(&values[..3]),
        Err(CodecError::ValueCount { expected: 10, found: 3 })
    ));
    assert!(matches!(
        recipe.decode(&payload[1..]),
        Err(CodecError::PayloadLength { .. })
    ));
    assert_eq!(
        Recipe::from_type_names(1, &["DOUBLE".to_owned(), "NOT_FOUND".to_owned()]),
        Err(CodecError::UnknownDataType("NOT_FOUND".into()))
    );
}

#[test]
fn a_stream_decodes_package_by_package_and_waits_for_the_rest() {
    let mut stream = Package::Start.encode().expect("encodes");
    let second = Package::SetupInputs {
        names: vec!["input_int_register_24".into(), "input_double_register_24".into()],
    }
    .encode()
    .expect("encodes");
    stream.extend(&second);
    let (first, used) = decode(&stream, Direction::ToController).expect("first");
    assert_eq!((first, used), (Package::Start, 3));
    let rest = &stream[used..];
    for cut in 0..rest.len() {
        assert!(
            matches!(
                decode(&rest[..cut], Direction::ToController),
                Err(CodecError::Incomplete { .. })
            ),
            "a prefix of {cut} bytes is incomplete"
        );
    }
    assert!(decode(rest, Direction::ToController).is_ok());
}

#[test]
fn malformed_packages_are_errors_and_random_bytes_never_panic() {
    let to = Direction::ToController;
    let from = Direction::FromController;
    assert_eq!(decode(&hex("00 02 56"), to), Err(CodecError::SizeTooSmall(2)));
    assert_eq!(decode(&hex("00 03 7a"), to), Err(CodecError::UnknownType(0x7a)));
    assert!(matches!(
        decode(&hex("00 05 53 01 02"), from),
        Err(CodecError::PayloadLength { kind: 'S', .. })
    ));
    assert!(matches!(
        decode(&hex("00 04 56 02"), to),
        Err(CodecError::PayloadLength { kind: 'V', .. })
    ));
    // A text message whose lengths run past its end, and one with level 9.
    assert!(matches!(
        decode(&hex("00 06 4d 09 41 42"), from),
        Err(CodecError::PayloadLength { kind: 'M', .. })
    ));
    assert_eq!(
        decode(&hex("00 07 4d 01 41 00 09"), from),
        Err(CodecError::MessageLevel(9))
    );
    assert!(matches!(
        decode(&hex("00 05 49 ff fe"), to),
        Err(CodecError::NotText { kind: 'I', .. })
    ));
    let mut long = vec![0, 0, b'I'];
    long.extend(std::iter::repeat_n(b'a', MAX_NAMES_LEN + 1));
    let size = long.len() as u16;
    long[..2].copy_from_slice(&size.to_be_bytes());
    assert_eq!(decode(&long, to), Err(CodecError::NamesTooLong(MAX_NAMES_LEN + 1)));
    let huge = Package::DataPackage {
        recipe_id: 1,
        payload: vec![0; 70_000],
    };
    assert!(matches!(huge.encode(), Err(CodecError::TooLarge(_))));

    let mut rng = rng(77);
    let types = [b'V', b'v', b'M', b'U', b'O', b'I', b'S', b'P', 0, 255];
    for _ in 0..20_000 {
        let len = rng.random_range(0..64);
        let mut bytes: Vec<u8> = (0..len).map(|_| rng.random()).collect();
        if bytes.len() >= 3 && rng.random_bool(0.8) {
            // Mostly plausible headers, so that the payload parsers are reached.
            let size = rng.random_range(0..=bytes.len()) as u16;
            bytes[..2].copy_from_slice(&size.to_be_bytes());
            bytes[2] = types[rng.random_range(0..types.len())];
        }
        for direction in [to, from] {
            if let Ok((_, used)) = decode(&bytes, direction) {
                assert!(used >= 3 && used <= bytes.len());
            }
        }
    }
}

#[test]
fn the_field_table_knows_what_real_clients_ask_for() {
    assert_eq!(output_type("timestamp"), Some(DataType::Double));
    assert_eq!(output_type("actual_q"), Some(DataType::Vector6d));
    assert_eq!(output_type("actual_tool_accelerometer"), Some(DataType::Vector3d));
    assert_eq!(output_type("joint_mode"), Some(DataType::Vector6Int32));
    assert_eq!(output_type("runtime_state"), Some(DataType::Uint32));
    assert_eq!(output_type("actual_digital_input_bits"), Some(DataType::Uint64));
    assert_eq!(output_type("output_double_register_47"), Some(DataType::Double));
    assert_eq!(output_type("output_double_register_48"), None);
    assert_eq!(output_type("output_double_register_07"), None);
    assert_eq!(output_type("output_bit_register_63"), None);
    assert_eq!(output_type("output_bit_register_64"), Some(DataType::Bool));
    assert_eq!(output_type("input_int_register_0"), None, "inputs are not outputs");
    assert_eq!(input_type("input_int_register_24"), Some(DataType::Int32));
    assert_eq!(input_type("input_double_register_7"), Some(DataType::Double));
    assert_eq!(input_type("standard_digital_output_mask"), Some(DataType::Uint8));
    assert_eq!(input_type("actual_q"), None);
    // ur_rtde's default receive recipe (ur5-facts.md §4.1) plus its version-dependent names.
    let default_recipe = "timestamp, target_q, target_qd, target_qdd, target_current, target_moment, actual_q, \
        actual_qd, actual_current, joint_control_output, actual_TCP_pose, actual_TCP_speed, actual_TCP_force, \
        target_TCP_pose, target_TCP_speed, actual_digital_input_bits, joint_temperatures, actual_execution_time, \
        robot_mode, joint_mode, safety_mode, actual_tool_accelerometer, speed_scaling, target_speed_fraction, \
        actual_momentum, actual_main_voltage, actual_robot_voltage, actual_robot_current, actual_joint_voltage, \
        actual_digital_output_bits, runtime_state, standard_analog_input0, standard_analog_input1, \
        standard_analog_output0, standard_analog_output1, robot_status_bits, safety_status_bits, ft_raw_wrench, \
        actual_current_as_torque, payload, payload_cog, payload_inertia, output_int_register_2, \
        output_int_register_26, output_double_register_12, output_double_register_43";
    for name in default_recipe.split(',').map(str::trim) {
        assert!(output_type(name).is_some(), "{name} is known");
    }
}
