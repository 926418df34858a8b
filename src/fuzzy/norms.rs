//! The norms of the inference: how antecedents combine (AND: a t-norm, OR: an s-norm), how a
//! rule's strength shapes its consequent (implication) and how the consequents of all rules
//! combine (aggregation), as MATLAB names them: min and prod, max and probor (a + b − ab), and sum. The engine
//! (`rules.rs`, `engine.rs`) applies them.

/// AND of two memberships.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AndMethod {
    Min,
    Prod,
}
/// OR of two memberships.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OrMethod {
    Max,
    Probor,
}
/// A rule's consequent set at strength w.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImpMethod {
    Min,
    Prod,
}
/// The aggregate of the rules' consequent sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AggMethod {
    Max,
    Sum,
    Probor,
}
