`default_nettype none
// Bench wrapper: the quantizer in all six rounding x overflow modes, 16 -> 8
// bits (exhaustive) and 33 -> 16 bits (random), shift amount from the bench.
module tb_quantize (
  input  wire [15:0] i_a,
  input  wire [32:0] i_b,
  input  wire [4:0]  i_shift,
  output wire [47:0] o_a,    // six 8-bit words: mode m = 2*rnd + ovf at bits 8m+7:8m
  output wire [5:0]  o_a_ovf,
  output wire [95:0] o_b,    // six 16-bit words
  output wire [5:0]  o_b_ovf
);
  genvar r, o;
  generate
    for (r = 0; r < 3; r = r + 1) begin : g_r
      for (o = 0; o < 2; o = o + 1) begin : g_o
        rheo_quantize #(.IW(16), .OW(8), .SW(5), .RND(r), .OVF(o)) u_a (
          .i_value(i_a), .i_shift(i_shift), .o_word(o_a[8*(2*r+o)+7:8*(2*r+o)]), .o_ovf(o_a_ovf[2*r+o]));
        rheo_quantize #(.IW(33), .OW(16), .SW(5), .RND(r), .OVF(o)) u_b (
          .i_value(i_b), .i_shift(i_shift), .o_word(o_b[16*(2*r+o)+15:16*(2*r+o)]), .o_ovf(o_b_ovf[2*r+o]));
      end
    end
  endgenerate
endmodule
`default_nettype wire
