`default_nettype none
// Bench wrapper: 16 x 16-bit constant multiplier into 16 bits, three roundings
// (wrap) and half-up saturate.
module tb_cmul (
  input  wire [15:0] i_x,
  input  wire [15:0] i_c,
  input  wire [4:0]  i_w,
  output wire [63:0] o_word,  // m = 0 truncate, 1 half-up, 2 half-even, 3 half-up saturate
  output wire [3:0]  o_ovf
);
  genvar m;
  generate
    for (m = 0; m < 4; m = m + 1) begin : g_m
      rheo_cmul #(.XW(16), .CW(16), .OW(16), .SW(5), .RND(m == 3 ? 1 : m), .OVF(m == 3 ? 1 : 0)) u_m (
        .i_x(i_x), .i_c(i_c), .i_w(i_w), .o_word(o_word[16*m+15:16*m]), .o_ovf(o_ovf[m]));
    end
  endgenerate
endmodule
`default_nettype wire
