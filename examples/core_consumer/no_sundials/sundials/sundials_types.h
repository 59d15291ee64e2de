// The core consumer must not see SUNDIALS: this stand-in shadows the real header.
#error "walker::core consumer: a SUNDIALS header was included (sundials/sundials_types.h)"
