`default_nettype none
// Pipelined divider of stage (3): linv = 1 / len (docs/fixed-point.md 2.2;
// C++: ReciprocalOperator::applyIterative). Dividend 2^(FI+FO), restoring
// division with one quotient bit per stage (FI+FO+1 stages), rounded by RND
// (half-up: +1 when 2 rem >= D; half-even: +1 when 2 rem > D, or = D and q
// odd) and fitted into OW bits. A divisor <= 0 gives the largest word and
// o_ovf. Latency FI+FO+3 clocks, one new operand every clock.
module rheo_recip #(
  parameter integer IW  = 16,  // divisor word (signed)
  parameter integer FI  = 8,   // its fraction bits
  parameter integer FO  = 8,   // fraction bits of the quotient register
  parameter integer OW  = 16,
  parameter integer RND = 1,
  parameter integer OVF = 0
) (
  input  wire          i_clk,
  input  wire [IW-1:0] i_value,
  output wire [OW-1:0] o_quot,
  output wire          o_ovf
);
  localparam integer NQ   = FI + FO + 1;  // quotient bits
  localparam integer REMW = IW + 1;       // rem < D < 2^(IW-1), shifted once

  reg [IW-1:0]   d_r    [0:NQ];
  reg [NQ-1:0]   q_r    [0:NQ];
  reg [REMW-1:0] rem_r  [0:NQ];
  reg            zero_r [0:NQ];

  always @(posedge i_clk) begin
    d_r[0]    <= i_value;
    zero_r[0] <= i_value[IW-1] || (i_value == {IW{1'b0}});
    q_r[0]    <= {NQ{1'b0}};
    rem_r[0]  <= {REMW{1'b0}};
  end

  genvar s;
  generate
    for (s = 0; s < NQ; s = s + 1) begin : g_iter
      // bit NQ-1-s of the dividend 2^(NQ-1): one only in the first stage
      wire            nbit = (s == 0);
      wire [REMW-1:0] rem2 = {rem_r[s][REMW-2:0], nbit};
      wire [REMW-1:0] dext = {1'b0, d_r[s]};
      wire            take = (rem2 >= dext);
      always @(posedge i_clk) begin
        d_r[s+1]    <= d_r[s];
        zero_r[s+1] <= zero_r[s];
        q_r[s+1]    <= {q_r[s][NQ-2:0], take};
        rem_r[s+1]  <= take ? (rem2 - dext) : rem2;
      end
    end
  endgenerate

  wire [REMW:0] twice = {rem_r[NQ], 1'b0};
  wire [REMW:0] dwide = {2'b00, d_r[NQ]};
  wire inc = (RND == 1) ? (twice >= dwide)
           : (RND == 2) ? ((twice > dwide) || ((twice == dwide) && q_r[NQ][0]))
           : 1'b0;
  rheo_fit #(.NB(NQ), .OW(OW), .RND(RND), .OVF(OVF)) u_fit (
    .i_clk(i_clk), .i_value(q_r[NQ]), .i_inc(inc), .i_bad(zero_r[NQ]), .i_bad_word({1'b0, {(OW-1){1'b1}}}),
    .o_word(o_quot), .o_ovf(o_ovf));
endmodule
`default_nettype wire
