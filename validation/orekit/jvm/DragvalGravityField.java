// Orekit's Holmes-Featherstone field, reaching its body frame without the frame tree.
//
// HolmesFeatherstoneAttractionModel.acceleration asks the frame tree for body-to-inertial at
// every evaluation and inverts it: for the tabulated Earth frame, a child of the propagation
// frame whose transform is computed once per date (DragvalTabulatedEarthFrame), that walk and
// the two compositions and inverse around it cost about a fifth of the field's evaluation
// (measured: 1.00 -> 0.79 us a call, 10 x 10, after warm-up). Here, when the state's frame is
// the body frame's parent, the provider's inertial-to-body transform is used as it is, and the
// gradient is Holmes-Featherstone's own: the acceleration differs only by the rounding of the
// inverse the tree would have taken (tests/test_jvm_helpers.py). Any other frame takes the tree.
//
// (Tried and not kept: Cunningham's Cartesian recursion, Montenbruck & Gill 3.2.5, in place of
// the gradient: 1.9e-15 of Orekit's acceleration but no faster at degree 10, 0.62 us each.)

import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.orekit.forces.gravity.HolmesFeatherstoneAttractionModel;
import org.orekit.forces.gravity.potential.NormalizedSphericalHarmonicsProvider;
import org.orekit.frames.Frame;
import org.orekit.frames.StaticTransform;
import org.orekit.propagation.SpacecraftState;
import org.orekit.time.AbsoluteDate;

public class DragvalGravityField extends HolmesFeatherstoneAttractionModel {

    private final Frame bodyFrame;

    public DragvalGravityField(Frame centralBodyFrame, NormalizedSphericalHarmonicsProvider provider) {
        super(centralBodyFrame, provider);
        this.bodyFrame = centralBodyFrame;
    }

    @Override
    public Vector3D acceleration(SpacecraftState s, double[] parameters) {
        final AbsoluteDate date = s.getDate();
        final Frame frame = s.getFrame();
        final StaticTransform toBody = bodyFrame.getParent() == frame
                ? bodyFrame.getTransformProvider().getStaticTransform(date)
                : frame.getStaticTransformTo(bodyFrame, date);
        final double[] g = gradient(date, toBody.transformPosition(s.getPosition()), parameters[0]);
        return toBody.getRotation().applyInverseTo(new Vector3D(g[0], g[1], g[2]));
    }
}
