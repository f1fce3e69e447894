`default_nettype none
// Constant multiplier with a static decimal point (Fig. 7, eq. 11-13;
// C++: ConstantMultiplier::apply). The constant word i_c has i_w fraction
// bits (host-loaded, so one circuit serves every model); the exact product
// with i_x has fracX + i_w fraction bits and is stored into an OW-bit
// register with fracX fraction bits: a right shift by i_w with rounding.
// Combinational: the caller registers the output (one MULT18X18 for 16 bits).
module rheo_cmul #(
  parameter integer XW  = 16,  // input word
  parameter integer CW  = 16,  // constant word
  parameter integer OW  = 16,  // output register
  parameter integer SW  = 5,   // bits of the decimal point shift
  parameter integer RND = 1,
  parameter integer OVF = 0
) (
  input  wire [XW-1:0] i_x,
  input  wire [CW-1:0] i_c,
  input  wire [SW-1:0] i_w,
  output wire [OW-1:0] o_word,
  output wire          o_ovf
);
  wire signed [XW+CW-1:0] prod = $signed(i_x) * $signed(i_c);

  rheo_quantize #(.IW(XW+CW), .OW(OW), .SW(SW), .RND(RND), .OVF(OVF)) u_q (
    .i_value(prod), .i_shift(i_w), .o_word(o_word), .o_ovf(o_ovf));
endmodule
`default_nettype wire
