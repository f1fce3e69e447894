`default_nettype none
// Pipelined square root of stage (3) (docs/fixed-point.md 2.1; C++:
// SqrtOperator::applyIterative). The signed input word is aligned by ALIGN
// bits (2*out.frac - in.frac), the restoring digit-by-digit recurrence takes
// one root bit per stage (RB/2 stages), and the root is rounded (half-up and
// half-even: +1 when rem > root) and fitted into OW bits. A negative input
// gives 0 and o_ovf. Latency RB/2 + 2 clocks (input and output registers),
// one new operand every clock.
module rheo_sqrt #(
  parameter integer IW    = 32,  // input word (signed)
  parameter integer OW    = 16,  // output word
  parameter integer ALIGN = 0,   // 2*out.frac - in.frac
  parameter integer RND   = 1,
  parameter integer OVF   = 0
) (
  input  wire          i_clk,
  input  wire [IW-1:0] i_value,
  output wire          o_ovf,  // the radicand was negative (o_root 0) or the root does not fit
  output wire [OW-1:0] o_root
);
  localparam integer RB0  = IW - 1 + ALIGN;    // bits of the largest radicand
  localparam integer RB   = RB0 + (RB0 % 2);   // rounded up to even
  localparam integer N    = RB / 2;            // iterations
  localparam integer REMW = N + 3;

  reg [RB-1:0]   rad_r  [0:N];
  reg [N-1:0]    root_r [0:N];
  reg [REMW-1:0] rem_r  [0:N];
  reg            neg_r  [0:N];

  always @(posedge i_clk) begin
    root_r[0] <= {N{1'b0}};
    rem_r[0]  <= {REMW{1'b0}};
    neg_r[0]  <= i_value[IW-1];
    rad_r[0]  <= {{(RB-IW+1){1'b0}}, i_value[IW-2:0]} << ALIGN;
  end

  genvar s;
  generate
    for (s = 0; s < N; s = s + 1) begin : g_iter
      wire [REMW-1:0] rem2  = {rem_r[s][REMW-3:0], rad_r[s][RB-1:RB-2]};
      wire [REMW-1:0] trial = {{(REMW-N-2){1'b0}}, root_r[s], 2'b01};
      wire            take  = (rem2 >= trial);
      always @(posedge i_clk) begin
        neg_r[s+1]  <= neg_r[s];
        rad_r[s+1]  <= rad_r[s] << 2;
        root_r[s+1] <= {root_r[s][N-2:0], take};
        rem_r[s+1]  <= take ? (rem2 - trial) : rem2;
      end
    end
  endgenerate

  wire inc = (RND != 0) && (rem_r[N] > {{(REMW-N){1'b0}}, root_r[N]});
  rheo_fit #(.NB(N), .OW(OW), .RND(RND), .OVF(OVF)) u_fit (
    .i_clk(i_clk), .i_value(root_r[N]), .i_inc(inc), .i_bad(neg_r[N]), .i_bad_word({OW{1'b0}}),
    .o_word(o_root), .o_ovf(o_ovf));
endmodule
`default_nettype wire
