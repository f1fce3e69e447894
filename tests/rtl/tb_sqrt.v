`default_nettype none
// Bench wrapper: the square root for lensq (32 bits, 16 frac) -> Q7.8 in
// half-up and truncate, and Q7.8 -> Q7.8 (ALIGN 8) half-up saturate.
module tb_sqrt (
  input  wire        i_clk,
  input  wire [31:0] i_wide,
  input  wire [15:0] i_narrow,
  output wire [15:0] o_up,
  output wire        o_up_ovf,
  output wire [15:0] o_trunc,
  output wire        o_trunc_ovf,
  output wire [15:0] o_narrow,
  output wire        o_narrow_ovf
);
  rheo_sqrt #(.IW(32), .OW(16), .ALIGN(0), .RND(1), .OVF(0)) u_up (
    .i_clk(i_clk), .i_value(i_wide), .o_root(o_up), .o_ovf(o_up_ovf));
  rheo_sqrt #(.IW(32), .OW(16), .ALIGN(0), .RND(0), .OVF(0)) u_trunc (
    .i_clk(i_clk), .i_value(i_wide), .o_root(o_trunc), .o_ovf(o_trunc_ovf));
  rheo_sqrt #(.IW(16), .OW(16), .ALIGN(8), .RND(1), .OVF(1)) u_narrow (
    .i_clk(i_clk), .i_value(i_narrow), .o_root(o_narrow), .o_ovf(o_narrow_ovf));
endmodule
`default_nettype wire
