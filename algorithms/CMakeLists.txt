# algorithms/: pure computation on model data (no Qt Widgets, no GL).
add_library(coalesce_algorithms STATIC
    NeighbourGrid.cpp
    FrameLabelling.cpp
    DistanceCriterion.cpp
    GeometricCriterion.cpp
    EnergyCriterion.cpp
    CriterionRegistry.cpp
    OverlapMatrix.cpp
    ClusterTracker.cpp
    FlowGroupExtractor.cpp
    FlowGroupPositionExtractor.cpp
    ClusterPropertiesCalculator.cpp
    ObservablesCalculator.cpp
    ClusterRunRequest.cpp
    ClusterAnalysis.cpp
    MoleculeGrouping.cpp
    DiagramCrossings.cpp
    DiagramRows.cpp
    TrackExchanges.cpp
    TrackOrderSweep.cpp
    SpectralTrackOrder.cpp
    EvolutionLayout.cpp
    PartitionComparison.cpp
    FlickerDetector.cpp
    RecondensationDetector.cpp
    ArtefactDetector.cpp
)
target_link_libraries(coalesce_algorithms PUBLIC coalesce_model)
# Eigen only inside ClusterPropertiesCalculator.cpp (the gyration tensor's eigenvectors).
target_link_libraries(coalesce_algorithms PRIVATE Eigen3::Eigen)
