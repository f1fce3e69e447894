`default_nettype none
// A vector scaled by a word (stages (4) e = linv x_rel and (8) F_k = f e;
// C++: the fixed engine's mul of two registers): three W x W products, each
// exact in 2W bits (one MULT18X18 for W <= 18), stored into W bits by
// rheo_quantize, dropping i_shift fraction bits by RND and fitting by OVF.
// Components packed {z, y, x}. Combinational: the caller registers the output.
module rheo_scale #(
  parameter integer W   = 16,
  parameter integer SW  = 5,
  parameter integer RND = 1,
  parameter integer OVF = 0
) (
  input  wire [W-1:0]   i_s,
  input  wire [3*W-1:0] i_v,
  input  wire [SW-1:0]  i_shift,
  output wire [3*W-1:0] o_word,
  output wire [2:0]     o_ovf
);
  genvar c;
  generate
    for (c = 0; c < 3; c = c + 1) begin : g_c
      wire [2*W-1:0] p = $signed(i_s) * $signed(i_v[W*c +: W]);
      rheo_quantize #(.IW(2*W), .OW(W), .SW(SW), .RND(RND), .OVF(OVF)) u_q (
        .i_value(p), .i_shift(i_shift), .o_word(o_word[W*c +: W]), .o_ovf(o_ovf[c]));
    end
  endgenerate
endmodule
`default_nettype wire
