`default_nettype none
// Bench wrapper: the divider Q7.8 -> Q7.8 in the three roundings (wrap), and
// Q7.8 -> Q3.12 half-up saturate.
module tb_recip (
  input  wire        i_clk,
  input  wire [15:0] i_len,
  output wire [15:0] o_trunc,
  output wire [15:0] o_up,
  output wire [15:0] o_even,
  output wire [15:0] o_q312,
  output wire [3:0]  o_ovf
);
  rheo_recip #(.IW(16), .FI(8), .FO(8), .OW(16), .RND(0), .OVF(0)) u_t (
    .i_clk(i_clk), .i_value(i_len), .o_quot(o_trunc), .o_ovf(o_ovf[0]));
  rheo_recip #(.IW(16), .FI(8), .FO(8), .OW(16), .RND(1), .OVF(0)) u_u (
    .i_clk(i_clk), .i_value(i_len), .o_quot(o_up), .o_ovf(o_ovf[1]));
  rheo_recip #(.IW(16), .FI(8), .FO(8), .OW(16), .RND(2), .OVF(0)) u_e (
    .i_clk(i_clk), .i_value(i_len), .o_quot(o_even), .o_ovf(o_ovf[2]));
  rheo_recip #(.IW(16), .FI(8), .FO(12), .OW(16), .RND(1), .OVF(1)) u_q (
    .i_clk(i_clk), .i_value(i_len), .o_quot(o_q312), .o_ovf(o_ovf[3]));
endmodule
`default_nettype wire
