# A command for end effector id; args is JSON; sender and sequence come back in its state.
uint32 id
string command

# Command names (string constants: no comments on these lines).
string CMD_NO_OP = no_op
string CMD_SET = set
string CMD_CONFIGURE = configure
string CMD_REBOOT = reboot
string CMD_RESET = reset
string CMD_CALIBRATE = calibrate
string CMD_CLEAR_CALIBRATION = clear_calibration
string CMD_PREPARE_TO_GRIP = prepare_to_grip
string CMD_GRIP = grip
string CMD_RELEASE = release
string CMD_GO = go
string CMD_STOP = stop

string args
string sender
uint32 sequence
