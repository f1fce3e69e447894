`default_nettype none
// Bench wrapper for the two digit-recurrence units of stage (3). The square
// root: lensq (32 bits, 16 frac) -> Q7.8 in half-up and truncate, and Q7.8 ->
// Q7.8 (ALIGN 8) half-up saturate. The divider: Q7.8 -> Q7.8 in the three
// roundings (wrap), and Q7.8 -> Q3.12 half-up saturate.
module tb_stage3 (
  input  wire        i_clk,
  input  wire [31:0] i_wide,
  input  wire [15:0] i_narrow,
  input  wire [15:0] i_len,
  output wire [15:0] o_sqrt_up,
  output wire        o_sqrt_up_ovf,
  output wire [15:0] o_sqrt_trunc,
  output wire        o_sqrt_trunc_ovf,
  output wire [15:0] o_sqrt_narrow,
  output wire        o_sqrt_narrow_ovf,
  output wire [15:0] o_recip_trunc,
  output wire [15:0] o_recip_up,
  output wire [15:0] o_recip_even,
  output wire [15:0] o_recip_q312,
  output wire [3:0]  o_recip_ovf
);
  rheo_sqrt #(.IW(32), .OW(16), .ALIGN(0), .RND(1), .OVF(0)) u_up (
    .i_clk(i_clk), .i_value(i_wide), .o_root(o_sqrt_up), .o_ovf(o_sqrt_up_ovf));
  rheo_sqrt #(.IW(32), .OW(16), .ALIGN(0), .RND(0), .OVF(0)) u_trunc (
    .i_clk(i_clk), .i_value(i_wide), .o_root(o_sqrt_trunc), .o_ovf(o_sqrt_trunc_ovf));
  rheo_sqrt #(.IW(16), .OW(16), .ALIGN(8), .RND(1), .OVF(1)) u_narrow (
    .i_clk(i_clk), .i_value(i_narrow), .o_root(o_sqrt_narrow), .o_ovf(o_sqrt_narrow_ovf));
  rheo_recip #(.IW(16), .FI(8), .FO(8), .OW(16), .RND(0), .OVF(0)) u_t (
    .i_clk(i_clk), .i_value(i_len), .o_quot(o_recip_trunc), .o_ovf(o_recip_ovf[0]));
  rheo_recip #(.IW(16), .FI(8), .FO(8), .OW(16), .RND(1), .OVF(0)) u_u (
    .i_clk(i_clk), .i_value(i_len), .o_quot(o_recip_up), .o_ovf(o_recip_ovf[1]));
  rheo_recip #(.IW(16), .FI(8), .FO(8), .OW(16), .RND(2), .OVF(0)) u_e (
    .i_clk(i_clk), .i_value(i_len), .o_quot(o_recip_even), .o_ovf(o_recip_ovf[2]));
  rheo_recip #(.IW(16), .FI(8), .FO(12), .OW(16), .RND(1), .OVF(1)) u_q (
    .i_clk(i_clk), .i_value(i_len), .o_quot(o_recip_q312), .o_ovf(o_recip_ovf[3]));
endmodule
`default_nettype wire
