// The papers' atmosphere: one density everywhere, co-rotating with the Earth.
//
// Orekit has no constant model; an exponential one with a 1e15 m scale height is constant to
// 2e-10 but converts every position to geodetic coordinates to find that out (~8 % of a
// constant-density replay, JFR profile). The velocity is Atmosphere's default: the co-rotating
// air of `bodyFrame`.

import org.hipparchus.CalculusFieldElement;
import org.hipparchus.geometry.euclidean.threed.FieldVector3D;
import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.orekit.frames.Frame;
import org.orekit.models.earth.atmosphere.Atmosphere;
import org.orekit.time.AbsoluteDate;
import org.orekit.time.FieldAbsoluteDate;

public final class DragvalConstantAtmosphere implements Atmosphere {

    private static final long serialVersionUID = 1L;

    private final Frame bodyFrame;
    private final double density;

    public DragvalConstantAtmosphere(Frame bodyFrame, double density) {
        this.bodyFrame = bodyFrame;
        this.density = density;
    }

    @Override
    public Frame getFrame() {
        return bodyFrame;
    }

    @Override
    public double getDensity(AbsoluteDate date, Vector3D position, Frame frame) {
        return density;
    }

    @Override
    public <T extends CalculusFieldElement<T>> T getDensity(FieldAbsoluteDate<T> date, FieldVector3D<T> position,
                                                            Frame frame) {
        return date.getField().getZero().add(density);
    }
}
