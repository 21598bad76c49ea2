# Per-joint commanded and measured state of the series-elastic arm joints, with the
# model effort terms; arrays are indexed like name.
Header header

string[] name
float64[] commanded_position
float64[] commanded_velocity
float64[] commanded_acceleration
float64[] commanded_effort
float64[] actual_position
float64[] actual_velocity
float64[] actual_effort
float64[] gravity_model_effort
float64[] gravity_only
float64[] hysteresis_model_effort
float64[] crosstalk_model_effort
float64 hystState
